/// @file bitmap_digits.h
/// The digits of the heat map's colour-bar labels (scene_renderer.h): a 3x5 pixel font drawn straight into an
/// image, so the pictures need no font library.
#pragma once

#include <string>

#include "swarm_coverage/sim/rgb_image.h"

namespace swarm_coverage {

/// Glyph size in glyph units: 3 wide, 5 high, and the advance from one character to the next.
constexpr int kDigitGlyphWidth = 3;
constexpr int kDigitGlyphHeight = 5;
constexpr int kDigitAdvance = 4;

/// Draws the digits of `text` (other characters are skipped) in `colour` with the top-left corner of the first
/// at pixel (x, y), each glyph pixel a `unit` x `unit` square [px], kDigitAdvance units per digit. Pixels
/// outside the image are left out.
void drawDigits(RgbImage* image, const std::string& text, int x, int y, int unit, Rgb colour);

}  // namespace swarm_coverage
