#include "offline/plan_checker.h"

#include <string>

namespace swarm_coverage {
namespace testing_support {

testing::AssertionResult areClosedWalks(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                                        const std::vector<Path>& walks) {
  if (walks.size() != starts.size()) {
    return testing::AssertionFailure() << walks.size() << " walks for " << starts.size() << " robots";
  }
  for (std::size_t i = 0; i < walks.size(); ++i) {
    const std::string defect = describeWalkDefect(graph, walks[i]);
    if (!defect.empty()) return testing::AssertionFailure() << "robot " << i << ": " << defect;
    if (walks[i].front() != starts[i]) {
      return testing::AssertionFailure() << "robot " << i << " starts at " << walks[i].front() << ", not " << starts[i];
    }
    if (walks[i].back() != starts[i]) {
      return testing::AssertionFailure() << "robot " << i << " ends at " << walks[i].back() << ", not at its start "
                                         << starts[i];
    }
  }
  return testing::AssertionSuccess();
}

testing::AssertionResult isValidClosedCoverage(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                                               const std::vector<Path>& walks) {
  testing::AssertionResult closed = areClosedWalks(graph, starts, walks);
  if (!closed) return closed;
  const std::vector<int> visits = countVisits(graph, walks);
  for (VertexId v : graph.vertices()) {
    if (visits[v] == 0) return testing::AssertionFailure() << "vertex " << v << " is never visited";
  }
  return testing::AssertionSuccess();
}

GridMap gridFromRows(const std::vector<std::string>& rows) {
  GridMap map(rows.empty() ? 0 : static_cast<int>(rows[0].size()), static_cast<int>(rows.size()));
  for (int r = 0; r < map.height(); ++r) {
    for (int c = 0; c < map.width(); ++c) map.setBlocked(r, c, rows[r][c] == '#');
  }
  return map;
}

}  // namespace testing_support
}  // namespace swarm_coverage
