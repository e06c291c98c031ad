#include "swarm_coverage/offline/lower_bound.h"

#include <gtest/gtest.h>

#include "offline/exact_solver.h"
#include "offline/plan_checker.h"
#include "swarm_coverage/offline/shortest_path_source.h"

namespace swarm_coverage {
namespace {

using testing_support::gridFromRows;

CoverageLowerBound boundOf(const NavigationGraph& graph, const std::vector<VertexId>& starts) {
  const AllPairsPaths d(graph);
  return closedWalkLowerBound(graph, starts, d);
}

TEST(LowerBound, HandValues) {
  // 2x2, one robot: counting 3/1 + 1 = 4 (even), distance 2 * 2 = 4; the optimum is 4.
  const NavigationGraph square(gridFromRows({"..", ".."}));
  CoverageLowerBound b = boundOf(square, {0});
  EXPECT_EQ(b.counting, 4);
  EXPECT_EQ(b.distance, 4);
  EXPECT_EQ(b.value, 4);
  EXPECT_EQ(testing_support::exactMinMaxCoverage(square, {0}), 4);
  EXPECT_EQ(b.colour, 4);  // 1 black cell besides the start, 2 white
  // Corridor of 5 from its end: counting 4 + 1 = 5 -> 6 (parity), colour 2 * 2 = 4, distance 2 * 4 = 8.
  const NavigationGraph corridor(gridFromRows({"....."}));
  b = boundOf(corridor, {0});
  EXPECT_EQ(b.counting, 6);
  EXPECT_EQ(b.colour, 4);
  EXPECT_EQ(b.distance, 8);
  EXPECT_EQ(b.value, 8);
  // 3x3, two robots at the centre: counting ceil(8 / 2) + 1 = 5 -> 6; distance 2 * 2 = 4.
  const NavigationGraph grid(gridFromRows({"...", "...", "..."}));
  b = boundOf(grid, {4, 4});
  EXPECT_EQ(b.counting, 6);
  EXPECT_EQ(b.distance, 4);
  EXPECT_EQ(b.value, 6);
  // Two distinct starts count as covered: 7 others over 2 robots -> 4 + 1 = 5 -> 6.
  EXPECT_EQ(boundOf(grid, {0, 8}).counting, 6);
  // A plus shape from its centre, one robot: 4 white arms around 1 black centre; counting 4 + 1 = 5 -> 6,
  // distance 2, colour 2 * 4 = 8: the robot must come back through the centre between arms (optimum 8).
  const NavigationGraph plus(gridFromRows({"#.#", "...", "#.#"}));
  b = boundOf(plus, {4});
  EXPECT_EQ(b.counting, 6);
  EXPECT_EQ(b.colour, 8);
  EXPECT_EQ(b.value, 8);
  EXPECT_EQ(testing_support::exactMinMaxCoverage(plus, {4}), 8);
  // Only starts: nothing to count.
  EXPECT_EQ(boundOf(NavigationGraph(gridFromRows({".."})), {0, 1}).value, 0);
}

TEST(LowerBound, IgnoresUnreachableVerticesAndRejectsBadStarts) {
  const NavigationGraph graph(gridFromRows({"..#..."}));
  EXPECT_EQ(boundOf(graph, {0}).value, 2);
  EXPECT_THROW(boundOf(graph, {2}), std::invalid_argument);
  EXPECT_THROW(boundOf(graph, {}), std::invalid_argument);
}

// Every connected map on a 3x3 and a 2x4 grid with 2..9 free cells; 1 robot, 2 robots sharing a start and
// 2 robots at the first and last free cell: the bound never exceeds the brute-force optimum, and it is tight
// on a good part of them.
TEST(LowerBound, NeverExceedsTheBruteForceOptimum) {
  int instances = 0;
  int tight = 0;
  for (const auto& size : std::vector<std::pair<int, int>>{{3, 3}, {4, 2}}) {
    const int cells = size.first * size.second;
    for (int mask = 0; mask < (1 << cells); ++mask) {
      GridMap map(size.first, size.second);
      for (int c = 0; c < cells; ++c) map.setBlocked(c, (mask >> c) & 1);
      const NavigationGraph graph(map);
      if (graph.vertexCount() < 2 || graph.components().count() != 1) continue;
      const VertexId first = graph.vertices().front();
      const VertexId last = graph.vertices().back();
      for (const std::vector<VertexId>& starts :
           std::vector<std::vector<VertexId>>{{first}, {first, first}, {first, last}}) {
        const int optimum = testing_support::exactMinMaxCoverage(graph, starts);
        const int bound = boundOf(graph, starts).value;
        ASSERT_LE(bound, optimum) << "map mask " << mask << " on " << size.first << "x" << size.second;
        EXPECT_EQ(optimum % 2, 0);
        ++instances;
        tight += bound == optimum ? 1 : 0;
      }
    }
  }
  EXPECT_GT(instances, 300);
  EXPECT_GT(tight, instances / 4);
}

}  // namespace
}  // namespace swarm_coverage
