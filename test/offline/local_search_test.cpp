#include "swarm_coverage/offline/local_search.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "offline/plan_checker.h"
#include "swarm_coverage/offline/lower_bound.h"
#include "swarm_coverage/offline/vrp_greedy.h"

namespace swarm_coverage {
namespace {

using testing_support::gridFromRows;
using testing_support::isValidClosedCoverage;

long longest(const std::vector<Path>& tours, const ShortestPathSource& d) {
  long best = 0;
  for (const Path& t : tours) best = std::max(best, tourLength(t, d));
  return best;
}

TEST(LocalSearch, TwoOptUntanglesACrossedTour) {
  // A 1x6 corridor visited 0 -> 3 -> 1 -> 4 -> 2 -> 5 -> 0 (length 3+2+3+2+3+5 = 18); the optimum is 10.
  const NavigationGraph graph(gridFromRows({"......"}));
  const AllPairsPaths d(graph);
  std::vector<Path> tours = {{0, 3, 1, 4, 2, 5, 0}};
  LocalSearchOptions options;
  options.perturb = false;
  const LocalSearchStats stats = improveTours(&tours, d, options);
  EXPECT_EQ(stats.initial_max, 18);
  EXPECT_EQ(stats.final_max, 10);
  EXPECT_TRUE(stats.converged);
  EXPECT_EQ(tourLength(tours[0], d), 10);
  EXPECT_TRUE(isValidClosedCoverage(graph, {0}, {expandTour(tours[0], d)}));
}

TEST(LocalSearch, RelocateShiftsWorkOffTheLongestTour) {
  // Two robots at the middle of a 1x7 corridor (start 3); robot 0 was given everything: 12 vs 0.
  // The min-max optimum sends each robot to one end: 6 and 6.
  const NavigationGraph graph(gridFromRows({"......."}));
  const AllPairsPaths d(graph);
  std::vector<Path> tours = {{3, 0, 1, 2, 4, 5, 6, 3}, {3, 3}};
  LocalSearchOptions options;
  options.perturb = false;
  const LocalSearchStats stats = improveTours(&tours, d, options);
  EXPECT_EQ(stats.initial_max, 12);
  EXPECT_EQ(stats.final_max, 6);
  EXPECT_EQ(tourLength(tours[0], d), 6);
  EXPECT_EQ(tourLength(tours[1], d), 6);
}

TEST(LocalSearch, NeverWorseThanTheGreedyAndStillValid) {
  const std::vector<GridMap> maps = {
      GridMap(8, 8),
      gridFromRows({".....#..", ".##.....", "..#.###.", "........", "###.#...", "....#.#."}),
      gridFromRows({"..........", ".########.", "..........", "########..", ".........."}),
  };
  for (const GridMap& map : maps) {
    const NavigationGraph graph(map);
    const AllPairsPaths d(graph);
    for (int robots : {1, 2, 3, 6}) {
      std::vector<VertexId> starts;
      for (int i = 0; i < robots; ++i) starts.push_back(graph.vertices()[(i * 13) % graph.vertexCount()]);
      OfflinePlan plan = planGreedyFloydWarshallFast(graph, starts, d);
      const long greedy = longest(plan.tours, d);
      LocalSearchOptions options;
      options.time_limit_s = 0.05;
      const LocalSearchStats stats = improveTours(&plan.tours, d, options);
      EXPECT_EQ(stats.initial_max, greedy);
      EXPECT_LE(stats.final_max, greedy);
      EXPECT_EQ(longest(plan.tours, d), stats.final_max);
      EXPECT_GE(stats.final_max, closedWalkLowerBound(graph, starts, d).value);
      std::vector<Path> walks;
      for (std::size_t i = 0; i < plan.tours.size(); ++i) {
        EXPECT_EQ(plan.tours[i].front(), starts[i]);
        walks.push_back(expandTour(plan.tours[i], d));
      }
      EXPECT_TRUE(isValidClosedCoverage(graph, starts, walks));
    }
  }
}

TEST(LocalSearch, ReachesTheBoundOnAnEvenFreeGrid) {
  // 6x6 from a corner: a Hamiltonian cycle of length 36 exists and the bound is 36; the greedy misses it
  // by a few moves; the search must close the gap (fixed seed and round cap, so the result does not depend on
  // the machine's speed; the budget is far above what 300 rounds need).
  const NavigationGraph graph(GridMap(6, 6));
  const AllPairsPaths d(graph);
  OfflinePlan plan = planGreedyFloydWarshallFast(graph, {0}, d);
  EXPECT_GT(longest(plan.tours, d), 36);
  LocalSearchOptions options;
  options.time_limit_s = 30.0;
  options.max_rounds = 300;
  const LocalSearchStats stats = improveTours(&plan.tours, d, options);
  EXPECT_EQ(closedWalkLowerBound(graph, {0}, d).value, 36);
  EXPECT_EQ(stats.final_max, 36);
  EXPECT_EQ(stats.rounds, 300);
  // With the bound as target the search stops as soon as it is met, long before the round cap.
  OfflinePlan again = planGreedyFloydWarshallFast(graph, {0}, d);
  options.target_max = 36;
  const LocalSearchStats early = improveTours(&again.tours, d, options);
  EXPECT_EQ(early.final_max, 36);
  EXPECT_LT(early.rounds, 300);
}

TEST(LocalSearch, RejectsOpenTours) {
  const NavigationGraph graph(gridFromRows({"..."}));
  const AllPairsPaths d(graph);
  std::vector<Path> tours = {{0, 1}};
  EXPECT_THROW(improveTours(&tours, d), std::invalid_argument);
  EXPECT_THROW(improveTours(nullptr, d), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
