#include "swarm_coverage/offline/astar.h"

#include <gtest/gtest.h>

#include "offline/plan_checker.h"
#include "swarm_coverage/offline/shortest_path_source.h"

namespace swarm_coverage {
namespace {

using testing_support::gridFromRows;

TEST(AStar, FindsShortestWalksAroundObstacles) {
  const NavigationGraph graph(gridFromRows({
      ".....",
      ".###.",
      "...#.",
      "#.##.",
      ".....",
  }));
  const AllPairsPaths bfs(graph);
  for (VertexId from : graph.vertices()) {
    for (VertexId to : graph.vertices()) {
      const Path path = findPathAStar(graph, from, to);
      ASSERT_EQ(describeWalkDefect(graph, path), "");
      EXPECT_EQ(path.front(), from);
      EXPECT_EQ(path.back(), to);
      EXPECT_EQ(pathLength(path), bfs.distance(from, to)) << from << " -> " << to;
    }
  }
  // Hand check: from the cell (2,0) to (2,2) the wall forces nothing; from (0,0) to (4,0) via column 1.
  EXPECT_EQ(pathLength(findPathAStar(graph, 0, 20)), 6);
}

TEST(AStar, UnreachableSameAndInvalid) {
  const NavigationGraph graph(gridFromRows({".#."}));
  EXPECT_TRUE(findPathAStar(graph, 0, 2).empty());
  EXPECT_EQ(findPathAStar(graph, 2, 2), Path({2}));
  EXPECT_THROW(findPathAStar(graph, 1, 2), std::out_of_range);
  EXPECT_THROW(findPathAStar(graph, 0, 9), std::out_of_range);
}

}  // namespace
}  // namespace swarm_coverage
