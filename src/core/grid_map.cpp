#include "swarm_coverage/core/grid_map.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace swarm_coverage {

GridMap::GridMap(int width, int height, bool blocked) {
  if (width < 0 || height < 0) throw std::invalid_argument("GridMap: negative size");
  if (height > 0 && width > std::numeric_limits<int>::max() / height) {
    throw std::invalid_argument("GridMap: width * height overflows");
  }
  width_ = width;
  height_ = height;
  blocked_.assign(static_cast<std::size_t>(width) * height, blocked ? 1 : 0);
}

bool GridMap::isBlocked(int row, int col) const {
  if (!contains(row, col)) throw std::out_of_range("GridMap: cell outside the grid");
  return blocked_[idOf(row, col)] != 0;
}

bool GridMap::isBlocked(VertexId id) const {
  if (!contains(id)) throw std::out_of_range("GridMap: cell id outside the grid");
  return blocked_[id] != 0;
}

void GridMap::setBlocked(int row, int col, bool blocked) {
  if (!contains(row, col)) throw std::out_of_range("GridMap: cell outside the grid");
  blocked_[idOf(row, col)] = blocked ? 1 : 0;
}

int GridMap::freeCount() const {
  int free = 0;
  for (std::uint8_t b : blocked_) free += b == 0;
  return free;
}

void GridMap::setCellSize(double size) {
  if (!(size > 0.0) || !std::isfinite(size)) throw std::invalid_argument("GridMap: cell size must be > 0");
  cell_size_ = size;
}

VertexId GridMap::cellAt(double x, double y) const {
  const double col = std::floor((x - origin_x_) / cell_size_);
  const double row_from_bottom = std::floor((y - origin_y_) / cell_size_);
  if (!(col >= 0.0 && col < width_ && row_from_bottom >= 0.0 && row_from_bottom < height_)) return -1;
  return idOf(height_ - 1 - static_cast<int>(row_from_bottom), static_cast<int>(col));
}

void GridMap::setOrigin(double x, double y) {
  origin_x_ = x;
  origin_y_ = y;
}

bool GridMap::operator==(const GridMap& other) const {
  return width_ == other.width_ && height_ == other.height_ && blocked_ == other.blocked_ &&
         cell_size_ == other.cell_size_ && origin_x_ == other.origin_x_ && origin_y_ == other.origin_y_;
}

}  // namespace swarm_coverage
