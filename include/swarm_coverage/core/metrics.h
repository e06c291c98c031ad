/// @file metrics.h
/// The one metrics module: path-length indexes of thesis ch. 5 and the coverage criterion of eq. 5.1.
#pragma once

#include <string>
#include <vector>

#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {

/// A robot's walk: the vertex ids it visits, its start first (interfaces.md).
using Path = std::vector<VertexId>;

/// Length l_i of a path in moves: len(path) - 1 (0 for an empty path).
int pathLength(const Path& path);

/// The performance indexes of thesis ch. 5 over the robots' paths [moves].
struct PathMetrics {
  int max_length = 0;       ///< max_i l_i, the thesis's main objective (eq. 4.1)
  long total_length = 0;    ///< sum_i l_i
  double std_length = 0.0;  ///< population standard deviation sqrt(mean((l_i - mean)^2))
};

/// Computes PathMetrics; all zeros for no paths.
PathMetrics computePathMetrics(const std::vector<Path>& paths);

/// Visit count per cell id: every occurrence of a vertex in any path counts once (a start counts as a visit).
/// @throw std::out_of_range for an id outside the graph's grid.
std::vector<int> countVisits(const NavigationGraph& graph, const std::vector<Path>& paths);

/// Number of free vertices visited fewer than `min_visits` times.
int countUndercovered(const NavigationGraph& graph, const std::vector<int>& visits, int min_visits);

/// Coverage criterion of thesis eq. 5.1 generalised to C visits: min_v c(v) >= min_visits over all free vertices.
bool isCoverageComplete(const NavigationGraph& graph, const std::vector<int>& visits, int min_visits);

/// Distance flown along a sampled trajectory [m]: the length of the polyline through the positions given, in
/// order (a launch run's "distance_m" per robot, from the vehicle's poses). Samples closer than `min_step_m` to
/// the last counted one are skipped, so that the noise of a hovering vehicle's poses does not add up (at most
/// min_step_m of the last stretch is thus left out).
class TrajectoryLength {
 public:
  /// @throw std::invalid_argument unless min_step_m >= 0.
  explicit TrajectoryLength(double min_step_m = 0.01);
  /// Adds the next position (x, y, z) [m]. @throw std::invalid_argument for a non-finite coordinate.
  void add(double x, double y, double z);
  /// Metres flown so far (0 before the second sample).
  double metres() const { return metres_; }

 private:
  double min_step_m_;
  bool started_ = false;
  double x_ = 0.0, y_ = 0.0, z_ = 0.0;  // the last counted sample
  double metres_ = 0.0;
};

/// Checks that `path` is a walk on `graph`: non-empty, every id a vertex, consecutive ids adjacent.
/// Returns an empty string when valid, otherwise a description of the first defect.
std::string describeWalkDefect(const NavigationGraph& graph, const Path& path);

}  // namespace swarm_coverage
