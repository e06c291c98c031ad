/// @file grid_map.h
/// The occupancy grid every map format is loaded into (thesis ch. 2, Fig. 2.2).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace swarm_coverage {

/// Identifier of a grid cell and of the navigation-graph vertex on it: `row * width + col`.
/// Row 0 is the first line of a text/Moving AI map and the top row of a map_server image.
using VertexId = int;

/// A row-major binary occupancy grid with its metric frame.
///
/// Metric frame (the ROS map_server convention): `origin_x`, `origin_y` [m] are the position of the
/// lower-left corner of the bottom row (row height-1, col 0); x grows with the column, y grows
/// towards row 0. The centre of cell (r, c) is therefore
/// (origin_x + (c + 0.5) * cell_size, origin_y + (height - 1 - r + 0.5) * cell_size).
class GridMap {
 public:
  /// An empty 0x0 map.
  GridMap() = default;

  /// A width x height map with every cell free (or every cell blocked).
  /// @throw std::invalid_argument if a dimension is negative or width*height overflows int.
  GridMap(int width, int height, bool blocked = false);

  int width() const { return width_; }
  int height() const { return height_; }
  /// Number of cells, width * height (also the number of possible vertex ids).
  int cellCount() const { return width_ * height_; }

  bool contains(int row, int col) const { return row >= 0 && row < height_ && col >= 0 && col < width_; }
  bool contains(VertexId id) const { return id >= 0 && id < cellCount(); }

  VertexId idOf(int row, int col) const { return row * width_ + col; }
  int rowOf(VertexId id) const { return id / width_; }
  int colOf(VertexId id) const { return id % width_; }

  /// @throw std::out_of_range outside the grid.
  bool isBlocked(int row, int col) const;
  /// @throw std::out_of_range outside the grid.
  bool isBlocked(VertexId id) const;
  bool isFree(VertexId id) const { return !isBlocked(id); }
  /// @throw std::out_of_range outside the grid.
  void setBlocked(int row, int col, bool blocked);
  void setBlocked(VertexId id, bool blocked) { setBlocked(rowOf(id), colOf(id), blocked); }

  /// Number of free cells.
  int freeCount() const;

  /// Edge length of a square cell [m]; > 0.
  double cellSize() const { return cell_size_; }
  /// @throw std::invalid_argument unless size > 0 and finite.
  void setCellSize(double size);
  double originX() const { return origin_x_; }
  double originY() const { return origin_y_; }
  void setOrigin(double x, double y);

  /// Centre of cell `id` in the map frame [m] (see the class comment).
  double cellCenterX(VertexId id) const { return origin_x_ + (colOf(id) + 0.5) * cell_size_; }
  double cellCenterY(VertexId id) const { return origin_y_ + (height_ - 1 - rowOf(id) + 0.5) * cell_size_; }

  /// The cell whose square contains the map-frame point (x, y) [m] (squares include their lower-left edges), or -1
  /// outside the map or for a non-finite point. Blocked cells are returned too.
  VertexId cellAt(double x, double y) const;

  /// Cells, row-major, 1 = blocked.
  const std::vector<std::uint8_t>& cells() const { return blocked_; }

  bool operator==(const GridMap& other) const;
  bool operator!=(const GridMap& other) const { return !(*this == other); }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> blocked_;
  double cell_size_ = 1.0;
  double origin_x_ = 0.0;
  double origin_y_ = 0.0;
};

}  // namespace swarm_coverage
