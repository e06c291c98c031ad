#include "swarm_coverage/sim/rgb_image.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace swarm_coverage {

RgbImage::RgbImage(int width, int height, Rgb fill) {
  if (width < 0 || height < 0) {
    throw std::invalid_argument("RgbImage: negative size " + std::to_string(width) + "x" + std::to_string(height));
  }
  if (width > 0 && height > std::numeric_limits<int>::max() / 3 / width) {
    throw std::invalid_argument("RgbImage: size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is too large");
  }
  width_ = width;
  height_ = height;
  data_.resize(static_cast<std::size_t>(width) * height * 3);
  for (std::size_t k = 0; k < data_.size(); k += 3) {
    data_[k] = fill.r;
    data_[k + 1] = fill.g;
    data_[k + 2] = fill.b;
  }
}

Rgb RgbImage::at(int x, int y) const {
  if (!contains(x, y)) {
    throw std::out_of_range("RgbImage::at: pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") outside a " +
                            std::to_string(width_) + "x" + std::to_string(height_) + " image");
  }
  const std::size_t k = (static_cast<std::size_t>(y) * width_ + x) * 3;
  Rgb colour;
  colour.r = data_[k];
  colour.g = data_[k + 1];
  colour.b = data_[k + 2];
  return colour;
}

void RgbImage::set(int x, int y, Rgb colour) {
  if (!contains(x, y)) {
    throw std::out_of_range("RgbImage::set: pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") outside a " +
                            std::to_string(width_) + "x" + std::to_string(height_) + " image");
  }
  const std::size_t k = (static_cast<std::size_t>(y) * width_ + x) * 3;
  data_[k] = colour.r;
  data_[k + 1] = colour.g;
  data_[k + 2] = colour.b;
}

}  // namespace swarm_coverage
