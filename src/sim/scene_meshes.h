/// @file scene_meshes.h
/// The geometry the scene renderer draws (private to src/sim): ground, buildings, cell borders and heat-map
/// cells as OpenGL vertex arrays, relative to the map centre [m] (float precision), z up.
#pragma once

#include <GL/gl.h>

#include <Eigen/Core>
#include <vector>

#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/sim/rgb_image.h"

namespace swarm_coverage {

/// Vertices with one colour each, drawn as one primitive type.
struct SceneMesh {
  GLenum mode = GL_TRIANGLES;
  std::vector<GLfloat> positions;  ///< x y z per vertex
  std::vector<GLubyte> colours;    ///< r g b per vertex

  void add(double x, double y, double z, Rgb c);
  /// Quad a-b-c-d (in order around its border) as two triangles.
  void addQuad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d,
               Rgb colour);
  /// Draws it in the current OpenGL context.
  void draw() const;
};

/// The ground plane under the whole map.
SceneMesh groundMesh(const GridMap& map);
/// One box `height` [m] tall per blocked cell: roofs kBuildingColour, side walls shaded by their direction. A
/// wall is built only where it faces a free cell or the map border, so neighbouring buildings merge into blocks.
SceneMesh buildingsMesh(const GridMap& map, double height);
/// The cell borders on the ground (GL_LINES).
SceneMesh cellBordersMesh(const GridMap& map);
/// One flat square per cell: blocked kHeatBlockedColour, free never visited kHeatUnvisitedColour, else
/// heatColour(count / max(max_count, 1)).
SceneMesh heatCellsMesh(const GridMap& map, const std::vector<int>& visit_counts, int max_count);

}  // namespace swarm_coverage
