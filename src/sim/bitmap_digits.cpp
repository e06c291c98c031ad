#include "swarm_coverage/sim/bitmap_digits.h"

#include <cstdint>

namespace swarm_coverage {

namespace {

/// One row per entry, top first; bit 2 is the left column.
constexpr std::uint8_t kDigitRows[10][kDigitGlyphHeight] = {
    {7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7}, {5, 5, 7, 1, 1},
    {7, 4, 7, 1, 7}, {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1}, {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7},
};

}  // namespace

void drawDigits(RgbImage* image, const std::string& text, int x, int y, int unit, Rgb colour) {
  for (char ch : text) {
    if (ch < '0' || ch > '9') continue;
    for (int row = 0; row < kDigitGlyphHeight; ++row) {
      for (int col = 0; col < kDigitGlyphWidth; ++col) {
        if (!(kDigitRows[ch - '0'][row] & (4 >> col))) continue;
        for (int dy = 0; dy < unit; ++dy) {
          for (int dx = 0; dx < unit; ++dx) {
            const int px = x + col * unit + dx, py = y + row * unit + dy;
            if (image->contains(px, py)) image->set(px, py, colour);
          }
        }
      }
    }
    x += kDigitAdvance * unit;
  }
}

}  // namespace swarm_coverage
