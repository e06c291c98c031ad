#include "swarm_coverage/offline/shortest_path_source.h"

#include <gtest/gtest.h>

#include "offline/plan_checker.h"
#include "swarm_coverage/offline/vrp_greedy.h"

namespace swarm_coverage {
namespace {

using testing_support::gridFromRows;

const GridMap& sampleMap() {
  static const GridMap map = gridFromRows({
      "....#...",
      ".##.#.#.",
      "...#..#.",
      "#.....#.",
      "..##.#..",
      "#...#...",
  });
  return map;
}

TEST(ShortestPathSources, AgreeOnDistancesAndGiveShortestWalks) {
  const NavigationGraph graph(sampleMap());
  const FloydWarshallPaths fw(graph);
  const AllPairsPaths all_pairs(graph);
  const OraclePaths oracle(graph, 1);  // a one-row cache still answers everything
  for (VertexId u : graph.vertices()) {
    for (VertexId v : graph.vertices()) {
      const int d = all_pairs.distance(u, v);
      ASSERT_EQ(fw.distance(u, v), d);
      ASSERT_EQ(oracle.distance(u, v), d);
      for (const ShortestPathSource* source : std::vector<const ShortestPathSource*>{&fw, &all_pairs, &oracle}) {
        const Path path = source->shortestPath(u, v);
        ASSERT_EQ(describeWalkDefect(graph, path), "");
        ASSERT_EQ(path.front(), u);
        ASSERT_EQ(path.back(), v);
        ASSERT_EQ(pathLength(path), d);
      }
    }
  }
  // Hand check: (0,0) -> (0,3) along row 0: 3 moves; (0,0) -> (0,5) around the walls: down column 0, along
  // row 2 to (2,2), row 3 to (3,4), up through (2,4), (2,5), (1,5): 11 moves.
  EXPECT_EQ(all_pairs.distance(0, 3), 3);
  EXPECT_EQ(all_pairs.distance(0, 5), 11);
}

TEST(ShortestPathSources, UnreachableAndInvalid) {
  const NavigationGraph graph(gridFromRows({"..#."}));
  const FloydWarshallPaths fw(graph);
  const AllPairsPaths all_pairs(graph);
  const OraclePaths oracle(graph);
  for (const ShortestPathSource* source : std::vector<const ShortestPathSource*>{&fw, &all_pairs, &oracle}) {
    EXPECT_EQ(source->distance(0, 3), -1);
    EXPECT_THROW(source->shortestPath(0, 3), std::invalid_argument);
    EXPECT_THROW(source->distance(0, 2), std::out_of_range);
    EXPECT_THROW(source->shortestPath(2, 0), std::out_of_range);
    EXPECT_EQ(source->shortestPath(1, 1), Path({1}));
  }
}

TEST(ShortestPathSources, FaithfulPlannerOnAlgorithm7MatchesFastPlannerOnBfsMatrix) {
  const NavigationGraph graph(sampleMap());
  const FloydWarshallPaths fw(graph);
  const AllPairsPaths all_pairs(graph);
  for (const std::vector<VertexId>& starts : std::vector<std::vector<VertexId>>{{0}, {0, 0, 0}, {0, 47}}) {
    const OfflinePlan faithful = planGreedyFloydWarshall(graph, starts, fw);
    const OfflinePlan fast = planGreedyFloydWarshallFast(graph, starts, all_pairs);
    EXPECT_EQ(faithful.tours, fast.tours);
    EXPECT_TRUE(testing_support::isValidClosedCoverage(graph, starts, faithful.walks));
    EXPECT_EQ(computePathMetrics(faithful.walks).max_length, computePathMetrics(fast.walks).max_length);
  }
}

}  // namespace
}  // namespace swarm_coverage
