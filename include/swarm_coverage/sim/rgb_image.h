/// @file rgb_image.h
/// A plain 8-bit RGB raster, the output of the scene renderer (issue 6, headless pictures).
#pragma once

#include <cstdint>
#include <vector>

namespace swarm_coverage {

/// One 8-bit RGB colour.
struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;

  bool operator==(const Rgb& other) const { return r == other.r && g == other.g && b == other.b; }
  bool operator!=(const Rgb& other) const { return !(*this == other); }
};

/// A width x height RGB image, rows stored top row first, 3 bytes per pixel (the PNG row order).
class RgbImage {
 public:
  /// An empty 0x0 image.
  RgbImage() = default;
  /// A width x height image filled with `fill`.
  /// @throw std::invalid_argument if a dimension is negative or width*height*3 overflows int.
  RgbImage(int width, int height, Rgb fill = Rgb());

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0 || height_ == 0; }
  bool contains(int x, int y) const { return x >= 0 && x < width_ && y >= 0 && y < height_; }

  /// Pixel in column `x`, row `y` (row 0 is the top row). @throw std::out_of_range outside the image.
  Rgb at(int x, int y) const;
  /// @throw std::out_of_range outside the image.
  void set(int x, int y, Rgb colour);

  /// The raw bytes: row-major, top row first, R G B per pixel; size width*height*3.
  const std::vector<std::uint8_t>& data() const { return data_; }
  std::vector<std::uint8_t>& data() { return data_; }

  bool operator==(const RgbImage& other) const {
    return width_ == other.width_ && height_ == other.height_ && data_ == other.data_;
  }
  bool operator!=(const RgbImage& other) const { return !(*this == other); }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> data_;
};

}  // namespace swarm_coverage
