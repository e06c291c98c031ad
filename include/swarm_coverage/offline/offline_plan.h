/// @file offline_plan.h
/// The result type every offline planner returns (thesis ch. 4, eqs. 4.1–4.3), and the helpers on tours that
/// all of them share: argument checks, post-insertion (§4.5) and tour length.
#pragma once

#include <vector>

#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/offline/shortest_path_source.h"

namespace swarm_coverage {

/// How a planner ended.
enum class PlanStatus {
  kComplete,  ///< every vertex of U was inserted
  kStuck,     ///< no admissible insertion was left while U was not empty (the paths are still valid closed walks)
};

/// The result of an offline planner.
struct OfflinePlan {
  PlanStatus status = PlanStatus::kComplete;
  std::vector<VertexId> starts;  ///< s_i, one per robot
  /// Per robot, the planner's own closed sequence: the inserted vertices only for the Floyd–Warshall
  /// planners (post-insertion), the full walk for the contextual planners (NN, A*).
  std::vector<Path> tours;
  /// Per robot, the full closed walk on the graph (start first and last; {s_i} for an empty tour).
  std::vector<Path> walks;
  int unvisited = 0;  ///< vertices never reached (0 when complete)
};

/// Checks a planner's starts: at least one, each a vertex of `graph`.
/// @throw std::invalid_argument naming `who` ("<who>: no robots", "<who>: start <id> is not a free cell").
void checkStarts(const NavigationGraph& graph, const std::vector<VertexId>& starts, const char* who);

/// Expands a closed tour of inserted vertices into the full walk by concatenating shortest walks between
/// consecutive vertices (the post-insertion of §4.5). A tour (s, s) becomes {s}.
/// @throw std::invalid_argument if the tour is empty or two consecutive vertices are not connected.
Path expandTour(const Path& tour, const ShortestPathSource& paths);

/// Length of a tour of inserted vertices: sum of d over consecutive vertices [moves].
/// @throw std::invalid_argument if two consecutive vertices are not connected.
long tourLength(const Path& tour, const ShortestPathSource& paths);

/// The longest of the tours' lengths [moves] (0 for no tour).
/// @throw std::invalid_argument if two consecutive vertices of a tour are not connected.
long longestTourLength(const std::vector<Path>& tours, const ShortestPathSource& paths);

}  // namespace swarm_coverage
