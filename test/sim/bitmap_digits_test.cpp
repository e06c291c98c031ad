// The colour-bar label font: exact glyph pixels, scaling, clipping at the image border.
#include "swarm_coverage/sim/bitmap_digits.h"

#include <gtest/gtest.h>

#include <string>

namespace swarm_coverage {
namespace {

constexpr Rgb kInk{0, 0, 0};
constexpr Rgb kPaper{255, 255, 255};

/// The image as rows of '#' (ink) and '.' (anything else).
std::string picture(const RgbImage& image) {
  std::string out;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) out += image.at(x, y) == kInk ? '#' : '.';
    out += '\n';
  }
  return out;
}

TEST(BitmapDigits, DrawsTheGlyphsSideBySide) {
  RgbImage image(8, 5, kPaper);
  drawDigits(&image, "10", 0, 0, 1, kInk);
  EXPECT_EQ(picture(image),
            ".#..###.\n"
            "##..#.#.\n"
            ".#..#.#.\n"
            ".#..#.#.\n"
            "###.###.\n");
}

TEST(BitmapDigits, ScalesByTheUnitSkipsOtherCharactersAndClips) {
  RgbImage image(5, 9, kPaper);
  drawDigits(&image, "-7", 0, 0, 2, kInk);  // '-' is skipped: the 7 starts at x = 0
  EXPECT_EQ(picture(image),
            "#####\n"
            "#####\n"
            "....#\n"
            "....#\n"
            "....#\n"
            "....#\n"
            "....#\n"
            "....#\n"
            "....#\n");  // the glyph's 6th column and last row fall outside: clipped
}

}  // namespace
}  // namespace swarm_coverage
