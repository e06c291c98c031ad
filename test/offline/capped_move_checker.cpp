#include "offline/capped_move_checker.h"

#include <gtest/gtest.h>

#include "offline/plan_checker.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/offline/offline_plan.h"
#include "swarm_coverage/offline/vrp_greedy.h"

namespace swarm_coverage {
namespace testing_support {

void expectCoverageKeptMonotoneAndReproducible(const std::vector<GridMap>& maps, const CappedMove& move,
                                               const std::vector<long>& caps, int min_shortened) {
  int shortened = 0;
  for (const GridMap& map : maps) {
    const NavigationGraph graph(map);
    const AllPairsPaths d(graph);
    const std::vector<VertexId> vertices = graph.vertices();
    const std::vector<VertexId> starts = {vertices.front(), vertices.back(), vertices[vertices.size() / 2]};
    const OfflinePlan greedy = planGreedyFloydWarshallFast(graph, starts, d);
    long previous_max = longestTourLength(greedy.tours, d);
    std::vector<Path> last;
    for (long cap : caps) {
      std::vector<Path> tours = greedy.tours;
      move(&tours, d, cap);
      std::vector<Path> again = greedy.tours;
      move(&again, d, cap);
      EXPECT_EQ(tours, again) << "cap " << cap;
      std::vector<Path> walks;
      for (const Path& t : tours) walks.push_back(expandTour(t, d));
      EXPECT_TRUE(isValidClosedCoverage(graph, starts, walks)) << "cap " << cap;
      const long now = longestTourLength(tours, d);
      EXPECT_LE(now, previous_max) << "a larger cap is never longer (cap " << cap << ")";
      previous_max = now;
      last = tours;
    }
    if (longestTourLength(last, d) < longestTourLength(greedy.tours, d)) ++shortened;
  }
  EXPECT_GE(shortened, min_shortened);
}

}  // namespace testing_support
}  // namespace swarm_coverage
