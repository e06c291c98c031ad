/// @file polyline_simplification.h
/// Thinning a dense trail (a simulator's, hundreds of points per straight leg) to about its corners before it
/// is drawn (scene_renderer.h).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace swarm_coverage {

/// The indices into `line` of the points a polyline needs to pass within about 2 `tolerance` [m] of every
/// original point, in order (Reumann-Witkam: a point is left out while it stays in the strip of half-width
/// `tolerance` around the line from the last kept point along the current direction, without going back along
/// it). Linear time. The first and the last point are always kept; an empty line gives no index.
std::vector<std::size_t> simplifyPolyline(const std::vector<Eigen::Vector3d>& line, double tolerance);

}  // namespace swarm_coverage
