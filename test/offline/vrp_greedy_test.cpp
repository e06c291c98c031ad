#include "swarm_coverage/offline/vrp_greedy.h"

#include <gtest/gtest.h>

#include "offline/exact_solver.h"
#include "offline/plan_checker.h"
#include "swarm_coverage/offline/shortest_path_source.h"

namespace swarm_coverage {
namespace {

using testing_support::gridFromRows;
using testing_support::isValidClosedCoverage;

int maxLength(const OfflinePlan& plan) { return computePathMetrics(plan.walks).max_length; }

TEST(VrpGreedyFloydWarshall, CorridorByHand) {
  // 0 1 2, start 0: insert 1 (cost 2), then 2 at p = 1 (cost 2, ties with p = 2, smallest p wins).
  const NavigationGraph graph(gridFromRows({"..."}));
  const AllPairsPaths d(graph);
  const OfflinePlan plan = planGreedyFloydWarshall(graph, {0}, d);
  EXPECT_EQ(plan.status, PlanStatus::kComplete);
  ASSERT_EQ(plan.tours.size(), 1u);
  EXPECT_EQ(plan.tours[0], Path({0, 2, 1, 0}));
  EXPECT_EQ(plan.walks[0], Path({0, 1, 2, 1, 0}));
}

TEST(VrpGreedyFloydWarshall, TwoByTwoByHand) {
  // ids 0 1 / 2 3. Iteration 1: v=1 (cost 2; v=2 ties, larger id). Iteration 2: v=2 and v=3 both cost 2,
  // v=2 wins, at p=1. Iteration 3: v=3 between 2 and 1 costs 0.
  const NavigationGraph graph(gridFromRows({"..", ".."}));
  const AllPairsPaths d(graph);
  const OfflinePlan plan = planGreedyFloydWarshall(graph, {0}, d);
  EXPECT_EQ(plan.tours[0], Path({0, 2, 3, 1, 0}));
  EXPECT_EQ(plan.walks[0], Path({0, 2, 3, 1, 0}));
  EXPECT_EQ(planGreedyFloydWarshallFast(graph, {0}, d).tours, plan.tours);
}

TEST(VrpGreedyFloydWarshall, SharedStartSplitsWorkByMinMaxIncrement) {
  // Both robots at the middle of "...": robot 0 takes 0 (first of the ties); then for vertex 2 robot 1's
  // tour gives 2 - L = 0 < robot 0's 4 - 2, so robot 1 takes it.
  const NavigationGraph graph(gridFromRows({"..."}));
  const AllPairsPaths d(graph);
  const OfflinePlan plan = planGreedyFloydWarshall(graph, {1, 1}, d);
  EXPECT_EQ(plan.tours, std::vector<Path>({{1, 0, 1}, {1, 2, 1}}));
  EXPECT_TRUE(isValidClosedCoverage(graph, plan.starts, plan.walks));
  EXPECT_EQ(maxLength(plan), 2);
}

TEST(VrpGreedyFloydWarshall, RobotWithNothingToDoStaysAtItsStart) {
  const NavigationGraph graph(gridFromRows({".."}));
  const AllPairsPaths d(graph);
  const OfflinePlan plan = planGreedyFloydWarshall(graph, {0, 0, 0}, d);
  EXPECT_EQ(plan.walks, std::vector<Path>({{0, 1, 0}, {0}, {0}}));
  EXPECT_TRUE(isValidClosedCoverage(graph, plan.starts, plan.walks));
}

std::vector<GridMap> sampleMaps() {
  return {
      gridFromRows({"......", "......", "......", "......", "......", "......"}),
      gridFromRows({".....#..", ".##.....", "..#.###.", "........", "###.#...", "....#.#."}),
      gridFromRows({"..........", ".########.", "..........", "########..", ".........."}),
      gridFromRows({"...#...", ".#...#.", ".#.#.#.", "...#..."}),
  };
}

std::vector<VertexId> firstFreeCells(const NavigationGraph& graph, int robots, bool spread) {
  std::vector<VertexId> starts;
  for (int i = 0; i < robots; ++i) {
    const int k = spread ? (i * (graph.vertexCount() - 1)) / std::max(1, robots - 1) : 0;
    starts.push_back(graph.vertices()[k]);
  }
  return starts;
}

TEST(VrpGreedyFloydWarshall, FastGivesTheFaithfulResult) {
  for (const GridMap& map : sampleMaps()) {
    const NavigationGraph graph(map);
    const AllPairsPaths d(graph);
    const OraclePaths oracle(graph, 1);
    for (int robots : {1, 2, 3, 5}) {
      for (bool spread : {false, true}) {
        const std::vector<VertexId> starts = firstFreeCells(graph, robots, spread);
        const OfflinePlan faithful = planGreedyFloydWarshall(graph, starts, d);
        const OfflinePlan fast = planGreedyFloydWarshallFast(graph, starts, d);
        EXPECT_EQ(faithful.tours, fast.tours) << robots << " robots, spread " << spread;
        // The generic (non-matrix) distance path of the fast planner too.
        EXPECT_EQ(planGreedyFloydWarshallFast(graph, starts, oracle).tours, fast.tours);
        EXPECT_EQ(faithful.walks, fast.walks);
        EXPECT_TRUE(isValidClosedCoverage(graph, starts, fast.walks));
        EXPECT_EQ(fast.status, PlanStatus::kComplete);
      }
    }
  }
}

TEST(VrpGreedyContextual, CorridorByHand) {
  const NavigationGraph graph(gridFromRows({"..."}));
  for (const OfflinePlan& plan : {planGreedyNearestNeighbour(graph, {0}), planGreedyAStar(graph, {0})}) {
    EXPECT_EQ(plan.status, PlanStatus::kComplete);
    EXPECT_EQ(plan.walks[0], Path({0, 1, 2, 1, 0}));
  }
}

TEST(VrpGreedyContextual, TwoByTwoByHand) {
  // ids 0 1 / 2 3, start 0. Both: iteration 1 inserts 1 -> (0,1,0). Iteration 2: every admissible triple
  // costs +2; v=2 at p=1 wins; its way back 2->1 is found by A*, whose tie between 0 and 3 (equal f and g)
  // goes to the smaller id: (0,2,0,1,0). Iteration 3, v=3 (+2): NN needs a neighbour of P(p-1), first at p=2
  // (after 2), way back 3->1->0; A* takes p=1 with way there 0->1->3 and the edge back to 2.
  const NavigationGraph graph(gridFromRows({"..", ".."}));
  EXPECT_EQ(planGreedyNearestNeighbour(graph, {0}).walks[0], Path({0, 2, 3, 1, 0, 1, 0}));
  EXPECT_EQ(planGreedyAStar(graph, {0}).walks[0], Path({0, 1, 3, 2, 0, 1, 0}));
}

TEST(VrpGreedyAllPlanners, ValidClosedCoverageOnSampleMaps) {
  for (const GridMap& map : sampleMaps()) {
    const NavigationGraph graph(map);
    const AllPairsPaths d(graph);
    for (int robots : {1, 2, 4}) {
      const std::vector<VertexId> starts = firstFreeCells(graph, robots, true);
      for (const OfflinePlan& plan : {planGreedyNearestNeighbour(graph, starts), planGreedyAStar(graph, starts),
                                      planGreedyFloydWarshall(graph, starts, d)}) {
        EXPECT_EQ(plan.status, PlanStatus::kComplete);
        EXPECT_EQ(plan.unvisited, 0);
        EXPECT_TRUE(isValidClosedCoverage(graph, starts, plan.walks));
      }
    }
  }
}

TEST(VrpGreedyAllPlanners, ReportStuckWhenPartOfTheMapIsUnreachable) {
  // The right cell cannot be reached from the start: a status, closed walks, one vertex unvisited.
  const NavigationGraph graph(gridFromRows({"..#."}));
  const AllPairsPaths d(graph);
  for (const OfflinePlan& plan : {planGreedyNearestNeighbour(graph, {0}), planGreedyAStar(graph, {0}),
                                  planGreedyFloydWarshall(graph, {0}, d), planGreedyFloydWarshallFast(graph, {0}, d)}) {
    EXPECT_EQ(plan.status, PlanStatus::kStuck);
    EXPECT_EQ(plan.unvisited, 1);
    EXPECT_TRUE(testing_support::areClosedWalks(graph, {0}, plan.walks));
    EXPECT_EQ(plan.walks[0], Path({0, 1, 0}));
  }
}

// Known optima of tiny maps (checked by hand, and by the exact solver), and a bound on each planner's gap to
// them: a planner that returns valid but wasteful walks (e.g. a depth-first walk, 2 (|V| - 1) moves) fails.
TEST(VrpGreedyAllPlanners, WithinAKnownGapOfTheOptimum) {
  struct Case {
    GridMap map;
    int robots;
    int optimum;  // why: see each line
  };
  const std::vector<Case> cases = {
      {gridFromRows({"...", "...", "..."}), 1, 10},     // 9 cells: a closed walk is even, >= 9 moves; a snake + 1
      {gridFromRows({"...", "...", "..."}), 2, 6},      // 7 others over 2 robots: >= 5, even; two 6-cycles
      {gridFromRows({"....", ".#..", "...."}), 1, 12},  // 11 cells: >= 11, even; the ring of 10 + a detour
      {gridFromRows({"..#", "...", "#.."}), 1, 8},      // 7 cells: >= 7, even; round the 2x2 twice-joined S
      {gridFromRows({"..#", "...", "#.."}), 2, 4},      // 5 others over 2 robots: >= 3 + 1, even; two 4-cycles
  };
  for (const Case& c : cases) {
    const NavigationGraph graph(c.map);
    const AllPairsPaths d(graph);
    const std::vector<VertexId> starts = firstFreeCells(graph, c.robots, true);
    ASSERT_EQ(testing_support::exactMinMaxCoverage(graph, starts), c.optimum);
    // The post-insertion planners come within 20 % of the optimum here, the contextual ones within 70 %.
    for (long length : {maxLength(planGreedyFloydWarshall(graph, starts, d)),
                        maxLength(planGreedyFloydWarshallFast(graph, starts, d))}) {
      EXPECT_GE(length, c.optimum);
      EXPECT_LE(length, 1.2 * c.optimum) << c.robots << " robots, optimum " << c.optimum;
    }
    for (long length :
         {maxLength(planGreedyAStar(graph, starts)), maxLength(planGreedyNearestNeighbour(graph, starts))}) {
      EXPECT_GE(length, c.optimum);
      EXPECT_LE(length, 1.7 * c.optimum) << c.robots << " robots, optimum " << c.optimum;
    }
  }
}

TEST(VrpGreedyAllPlanners, RejectBadStarts) {
  const NavigationGraph graph(gridFromRows({".#"}));
  const AllPairsPaths d(graph);
  EXPECT_THROW(planGreedyFloydWarshall(graph, {}, d), std::invalid_argument);
  EXPECT_THROW(planGreedyFloydWarshallFast(graph, {1}, d), std::invalid_argument);
  EXPECT_THROW(planGreedyAStar(graph, {5}), std::invalid_argument);
  EXPECT_THROW(planGreedyNearestNeighbour(graph, {1}), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
