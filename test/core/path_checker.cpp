#include "core/path_checker.h"

namespace swarm_coverage {

testing::AssertionResult isValidPath(const NavigationGraph& graph, const std::vector<VertexId>& path, VertexId from,
                                     VertexId to) {
  if (path.empty()) return testing::AssertionFailure() << "empty path from " << from << " to " << to;
  if (path.front() != from) return testing::AssertionFailure() << "path starts at " << path.front() << ", not " << from;
  if (path.back() != to) return testing::AssertionFailure() << "path ends at " << path.back() << ", not " << to;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!graph.isVertex(path[i]))
      return testing::AssertionFailure() << "path[" << i << "] = " << path[i] << " is blocked";
    if (i > 0 && !graph.adjacent(path[i - 1], path[i])) {
      return testing::AssertionFailure() << "path[" << i - 1 << "] = " << path[i - 1] << " and path[" << i
                                         << "] = " << path[i] << " are not adjacent";
    }
  }
  return testing::AssertionSuccess();
}

testing::AssertionResult isShortestPath(const NavigationGraph& graph, const std::vector<VertexId>& path, VertexId from,
                                        VertexId to, int moves) {
  const testing::AssertionResult valid = isValidPath(graph, path, from, to);
  if (!valid) return valid;
  if (static_cast<int>(path.size()) - 1 != moves) {
    return testing::AssertionFailure() << "path " << from << " -> " << to << " has " << path.size() - 1
                                       << " moves, expected " << moves;
  }
  return testing::AssertionSuccess();
}

}  // namespace swarm_coverage
