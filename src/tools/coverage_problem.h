/// @file coverage_problem.h
/// The map and starts of one coverage run, loaded and checked the one way that `plan`, `robots` and
/// `online` share (interfaces.md: the default start, "Unreachable cells").
#pragma once

#include <string>
#include <vector>

#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {
namespace tools {

/// What the robots are to cover, and from where.
struct CoverageProblem {
  NavigationGraph graph;         ///< the map's graph, with the cells unreachable from the starts blocked
  std::vector<VertexId> starts;  ///< one per robot
  int free_cells = 0;            ///< free cells of the whole map (unreachable ones included)
  int unreachable = 0;           ///< free cells not reachable from the starts (> 0 only with allow_unreachable)
};

/// Loads `map_path` (loadMap) and settles the starts: `starts` when given, else `robots` farthest-point
/// starts (farthestPointStarts) when `spread_starts`, else every robot at the first free cell in id order.
/// Returns false with `error` set (a message for `error: ...`, naming the map file) when the map cannot be
/// read or has no free cell, a start is not a free cell, or free cells are unreachable from the starts and
/// `allow_unreachable` is false; `problem` is then unspecified.
bool loadCoverageProblem(const std::string& map_path, int robots, const std::vector<VertexId>& starts,
                         bool spread_starts, bool allow_unreachable, CoverageProblem* problem, std::string* error);

/// `MAP: K of N free cells are unreachable from the start(s) (pass --allow-unreachable to cover only the
/// reachable part)`, the refusal of interfaces.md; `one_start` says "start" instead of "starts".
std::string unreachableMessage(const std::string& map_path, int unreachable, int free_cells, bool one_start);

}  // namespace tools
}  // namespace swarm_coverage
