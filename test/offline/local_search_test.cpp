#include "swarm_coverage/offline/local_search.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "offline/capped_move_checker.h"
#include "offline/plan_checker.h"
#include "swarm_coverage/offline/lower_bound.h"
#include "swarm_coverage/offline/vrp_greedy.h"

namespace swarm_coverage {
namespace {

using testing_support::expectCoverageKeptMonotoneAndReproducible;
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

TEST(TransferFromLongest, MovesBoundaryCellsUntilTheLongestCannotShrink) {
  // A 1x8 corridor with starts at both ends; robot 0 was given cells 1..6: 12 vs 0. The scan goes along the longest
  // tour: cell 6 alone (10, 2), then the domino 4, 5 (6, 6), the optimum; a third transfer would make robot 1 longest.
  const NavigationGraph graph(gridFromRows({"........"}));
  const AllPairsPaths d(graph);
  std::vector<Path> tours = {{0, 1, 2, 3, 4, 5, 6, 0}, {7, 7}};
  EXPECT_EQ(transferFromLongest(&tours, d, 100, Deadline::after(60.0)), 2);
  EXPECT_EQ(tourLength(tours[0], d), 6);
  EXPECT_EQ(tourLength(tours[1], d), 6);
  EXPECT_EQ(tours[0].front(), 0);
  EXPECT_EQ(tours[1].front(), 7);
  // A cap of 0 trials changes nothing.
  std::vector<Path> untouched = {{0, 1, 2, 3, 4, 5, 6, 0}, {7, 7}};
  EXPECT_EQ(transferFromLongest(&untouched, d, 0, Deadline::after(60.0)), 0);
  EXPECT_EQ(untouched, std::vector<Path>({{0, 1, 2, 3, 4, 5, 6, 0}, {7, 7}}));
}

TEST(TransferFromLongest, KeepsCoverageNeverLengthensAndIsReproducible) {
  const std::vector<GridMap> maps = {
      gridFromRows({".....#..", ".##.....", "..#.###.", "........", "###.#...", "....#.#."}),
      gridFromRows({"..........", ".########.", "..........", "########..", ".........."}),
      GridMap(7, 6),
  };
  expectCoverageKeptMonotoneAndReproducible(maps, [](std::vector<Path>* tours, const AllPairsPaths& d, long cap) {
    transferFromLongest(tours, d, cap, Deadline::after(60.0), 3);
  });
}

TEST(ResplitChainsFromLongest, MovesABlockOfCellsAtOnce) {
  // Two rooms of 2x3 cells joined by a door (column 3); robot 0 starts at the left room's corner and was given both
  // rooms, robot 1 (at the right room's far corner) only its start: 16 vs 0. Blocks of robot 0's cells move to robot 1
  // until each robot has its own room and robot 0 the door: 8 and 6, the optimum (closed walks on a grid are even,
  // and two walks of 6 cover at most 12 of the 13 cells).
  const NavigationGraph graph(gridFromRows({"...#...", "......."}));
  const AllPairsPaths d(graph);
  const VertexId s0 = 0;
  const VertexId s1 = 6;
  std::vector<Path> tours = {{s0, 1, 2, 9, 10, 11, 4, 5, 12, 13, 8, 7, s0}, {s1, s1}};
  ASSERT_EQ(tourLength(tours[0], d), 16);
  EXPECT_GE(resplitChainsFromLongest(&tours, d, 200, Deadline::after(60.0), 3), 1);
  EXPECT_EQ(tourLength(tours[0], d), 8);
  EXPECT_EQ(tourLength(tours[1], d), 6);
  EXPECT_EQ(tours[0].front(), s0);
  EXPECT_EQ(tours[1].front(), s1);
  std::vector<Path> walks;
  for (const Path& t : tours) walks.push_back(expandTour(t, d));
  EXPECT_TRUE(isValidClosedCoverage(graph, {s0, s1}, walks));
  // A cap of 0 trials changes nothing.
  std::vector<Path> untouched = {{s0, 1, 2, 9, 10, 11, 4, 5, 12, 13, 8, 7, s0}, {s1, s1}};
  EXPECT_EQ(resplitChainsFromLongest(&untouched, d, 0, Deadline::after(60.0)), 0);
  EXPECT_EQ(tourLength(untouched[0], d), 16);
}

TEST(ResplitChainsFromLongest, PassesWorkAlongAChainOfTours) {
  // A 1x15 corridor, starts at 0, 7 and 14; robot 0 has cells 1..6, robot 1 cells 8..12 and robot 2 cell 13 (12, 10
  // and 2). Robot 0 can only give cells to robot 1, which then gets as long (cell 6: 10 and 12), so neither a
  // transfer nor a chain of one split shortens the plan; with two splits robot 1 passes its far end on to robot 2,
  // and the chains go on to the optimum 0..4, 5..9, 10..14: 8, 8, 8.
  const NavigationGraph graph(gridFromRows({"..............."}));
  const AllPairsPaths d(graph);
  const std::vector<Path> given = {{0, 1, 2, 3, 4, 5, 6, 0}, {7, 8, 9, 10, 11, 12, 7}, {14, 13, 14}};
  std::vector<Path> transferred = given;
  EXPECT_EQ(transferFromLongest(&transferred, d, 200, Deadline::after(60.0), 3), 0);
  std::vector<Path> one_split = given;
  EXPECT_EQ(resplitChainsFromLongest(&one_split, d, 200, Deadline::after(60.0), 3, 1), 0);
  EXPECT_EQ(longest(one_split, d), 12);
  std::vector<Path> chained = given;
  EXPECT_GE(resplitChainsFromLongest(&chained, d, 200, Deadline::after(60.0), 3, 2), 1);
  for (const Path& t : chained) EXPECT_EQ(tourLength(t, d), 8);
  std::vector<Path> walks;
  for (const Path& t : chained) walks.push_back(expandTour(t, d));
  EXPECT_TRUE(isValidClosedCoverage(graph, {0, 7, 14}, walks));
}

TEST(ResplitChainsFromLongest, KeepsCoverageNeverLengthensAndIsReproducible) {
  const std::vector<GridMap> maps = {
      gridFromRows({".....#..", ".##.....", "..#.###.", "........", "###.#...", "....#.#."}),
      gridFromRows({"..........", ".########.", "..........", "########..", ".........."}),
      gridFromRows(
          {"...#...#...", "...........", "...#...#...", "##.###.##.#", "...#...#...", "...........", "...#...#..."}),
  };
  expectCoverageKeptMonotoneAndReproducible(maps, [](std::vector<Path>* tours, const AllPairsPaths& d, long cap) {
    resplitChainsFromLongest(tours, d, cap, Deadline::after(60.0), 3);
  });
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
