#include "scene_meshes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "swarm_coverage/sim/scene_renderer.h"

namespace swarm_coverage {

namespace {

// Brightness of a building's side walls in the perspective view, by outward normal (tops are 1).
constexpr double kShadeWest = 0.70;
constexpr double kShadeEast = 0.60;
constexpr double kShadeSouth = 0.85;
constexpr double kShadeNorth = 0.75;

Rgb shaded(Rgb colour, double factor) {
  Rgb out;
  out.r = static_cast<std::uint8_t>(std::lround(colour.r * factor));
  out.g = static_cast<std::uint8_t>(std::lround(colour.g * factor));
  out.b = static_cast<std::uint8_t>(std::lround(colour.b * factor));
  return out;
}

/// The map's extent [m] and its centre in the map frame [m].
struct Extent {
  explicit Extent(const GridMap& map)
      : x(map.width() * map.cellSize()),
        y(map.height() * map.cellSize()),
        centre_x(map.originX() + 0.5 * x),
        centre_y(map.originY() + 0.5 * y) {}
  double x, y, centre_x, centre_y;
};

/// The west, east, south and north edges of cell `id` relative to the map centre [m].
struct CellSides {
  CellSides(const GridMap& map, const Extent& extent, VertexId id) {
    const double size = map.cellSize();
    const double cx = map.cellCenterX(id) - extent.centre_x, cy = map.cellCenterY(id) - extent.centre_y;
    w = cx - 0.5 * size, e = cx + 0.5 * size, s = cy - 0.5 * size, n = cy + 0.5 * size;
  }
  double w, e, s, n;
};

}  // namespace

void SceneMesh::add(double x, double y, double z, Rgb c) {
  positions.push_back(static_cast<GLfloat>(x));
  positions.push_back(static_cast<GLfloat>(y));
  positions.push_back(static_cast<GLfloat>(z));
  colours.push_back(c.r);
  colours.push_back(c.g);
  colours.push_back(c.b);
}

void SceneMesh::addQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                        const Eigen::Vector3d& d, Rgb colour) {
  for (const Eigen::Vector3d* p : {&a, &b, &c, &a, &c, &d}) add(p->x(), p->y(), p->z(), colour);
}

void SceneMesh::draw() const {
  if (positions.empty()) return;
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, positions.data());
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, colours.data());
  glDrawArrays(mode, 0, static_cast<GLsizei>(positions.size() / 3));
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

SceneMesh groundMesh(const GridMap& map) {
  const Extent extent(map);
  const double x0 = -0.5 * extent.x, x1 = 0.5 * extent.x;
  const double y0 = -0.5 * extent.y, y1 = 0.5 * extent.y;
  SceneMesh ground;
  ground.addQuad({x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}, kGroundColour);
  return ground;
}

SceneMesh buildingsMesh(const GridMap& map, double height) {
  const Extent extent(map);
  const double h = height;
  auto blocked = [&map](int row, int col) { return map.contains(row, col) && map.isBlocked(row, col); };
  SceneMesh buildings;
  for (int row = 0; row < map.height(); ++row) {
    for (int col = 0; col < map.width(); ++col) {
      if (!map.isBlocked(row, col)) continue;
      const CellSides c(map, extent, map.idOf(row, col));
      const double w = c.w, e = c.e, s = c.s, n = c.n;
      buildings.addQuad({w, s, h}, {e, s, h}, {e, n, h}, {w, n, h}, kBuildingColour);
      if (!blocked(row + 1, col)) {
        buildings.addQuad({w, s, 0}, {e, s, 0}, {e, s, h}, {w, s, h}, shaded(kBuildingColour, kShadeSouth));
      }
      if (!blocked(row - 1, col)) {
        buildings.addQuad({e, n, 0}, {w, n, 0}, {w, n, h}, {e, n, h}, shaded(kBuildingColour, kShadeNorth));
      }
      if (!blocked(row, col - 1)) {
        buildings.addQuad({w, n, 0}, {w, s, 0}, {w, s, h}, {w, n, h}, shaded(kBuildingColour, kShadeWest));
      }
      if (!blocked(row, col + 1)) {
        buildings.addQuad({e, s, 0}, {e, n, 0}, {e, n, h}, {e, s, h}, shaded(kBuildingColour, kShadeEast));
      }
    }
  }
  return buildings;
}

SceneMesh cellBordersMesh(const GridMap& map) {
  const Extent extent(map);
  const double size = map.cellSize();
  const double x0 = -0.5 * extent.x, x1 = 0.5 * extent.x;
  const double y0 = -0.5 * extent.y, y1 = 0.5 * extent.y;
  SceneMesh grid;
  grid.mode = GL_LINES;
  for (int col = 0; col <= map.width(); ++col) {
    grid.add(x0 + col * size, y0, 0, kGridLineColour);
    grid.add(x0 + col * size, y1, 0, kGridLineColour);
  }
  for (int row = 0; row <= map.height(); ++row) {
    grid.add(x0, y0 + row * size, 0, kGridLineColour);
    grid.add(x1, y0 + row * size, 0, kGridLineColour);
  }
  return grid;
}

SceneMesh heatCellsMesh(const GridMap& map, const std::vector<int>& visit_counts, int max_count) {
  const Extent extent(map);
  SceneMesh cells;
  for (VertexId id = 0; id < map.cellCount(); ++id) {
    Rgb colour = kHeatBlockedColour;
    if (map.isFree(id)) {
      colour = visit_counts[id] == 0 ? kHeatUnvisitedColour
                                     : heatColour(static_cast<double>(visit_counts[id]) / std::max(max_count, 1));
    }
    const CellSides c(map, extent, id);
    cells.addQuad({c.w, c.s, 0}, {c.e, c.s, 0}, {c.e, c.n, 0}, {c.w, c.n, 0}, colour);
  }
  return cells;
}

}  // namespace swarm_coverage
