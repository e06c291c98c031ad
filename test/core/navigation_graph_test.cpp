#include "swarm_coverage/core/navigation_graph.h"

#include <gtest/gtest.h>

namespace swarm_coverage {
namespace {

/// The 4x4 example of the thesis repository README: a 2x2 obstacle on the right.
GridMap readmeExample() {
  GridMap map(4, 4);
  map.setBlocked(1, 2, true);
  map.setBlocked(1, 3, true);
  map.setBlocked(2, 2, true);
  map.setBlocked(2, 3, true);
  return map;
}

TEST(NavigationGraph, VerticesAreFreeCellsWithRowMajorIds) {
  const NavigationGraph graph(readmeExample());
  EXPECT_EQ(graph.vertexCount(), 12);
  EXPECT_EQ(graph.cellCount(), 16);
  EXPECT_TRUE(graph.isVertex(0));
  EXPECT_FALSE(graph.isVertex(6));   // row 1, col 2
  EXPECT_FALSE(graph.isVertex(16));  // outside
  EXPECT_FALSE(graph.isVertex(-1));
  EXPECT_EQ(graph.denseIndex(8), 6);  // 0,1,2,3,4,5 come first
  EXPECT_EQ(graph.vertices().front(), 0);
  EXPECT_EQ(graph.vertices().back(), 15);
}

TEST(NavigationGraph, FourConnectedNeighboursInIdOrder) {
  const NavigationGraph graph(readmeExample());
  const VertexRange n5 = graph.neighbours(5);  // row 1, col 1: up 1, left 4, down 9 (right is blocked)
  ASSERT_EQ(n5.size(), 3);
  EXPECT_EQ(n5[0], 1);
  EXPECT_EQ(n5[1], 4);
  EXPECT_EQ(n5[2], 9);
  EXPECT_EQ(graph.degree(3), 1);  // top-right corner: only left, the cell below is blocked
  EXPECT_TRUE(graph.neighbours(6).empty());
  EXPECT_TRUE(graph.adjacent(0, 1));
  EXPECT_FALSE(graph.adjacent(0, 5));  // diagonal
  EXPECT_FALSE(graph.adjacent(3, 4));  // consecutive ids on different rows
  EXPECT_THROW(graph.neighbours(16), std::out_of_range);
  // Each undirected edge counted once: the free 4x4 grid has 24; the 2x2 block removes its 4 inner
  // edges and the 6 that touch it.
  EXPECT_EQ(graph.edgeCount(), 14);
}

TEST(NavigationGraph, DegreeStatistics) {
  EXPECT_EQ(NavigationGraph(readmeExample()).minDegree(), 1);
  EXPECT_EQ(NavigationGraph(readmeExample()).maxDegree(), 3);  // no cell keeps all four
  const NavigationGraph free_grid{GridMap(5, 5)};
  EXPECT_EQ(free_grid.minDegree(), 2);
  EXPECT_EQ(free_grid.maxDegree(), 4);
  EXPECT_EQ(free_grid.edgeCount(), 2 * 5 * 4);
  EXPECT_EQ(NavigationGraph(GridMap(3, 3, true)).minDegree(), 0);
}

TEST(NavigationGraph, ComponentsAndReachability) {
  GridMap map(5, 3);  // a wall in column 2 splits it into two 2x3 halves
  for (int r = 0; r < 3; ++r) map.setBlocked(r, 2, true);
  const NavigationGraph graph(map);
  const Components c = graph.components();
  ASSERT_EQ(c.count(), 2);
  EXPECT_EQ(c.size[0], 6);
  EXPECT_EQ(c.size[1], 6);
  EXPECT_EQ(c.label[0], 0);
  EXPECT_EQ(c.label[4], 1);
  EXPECT_EQ(c.label[2], -1);

  int unreachable = -1;
  EXPECT_EQ(validateStarts(graph, {0}, &unreachable), "");
  EXPECT_EQ(unreachable, 6);
  EXPECT_EQ(validateStarts(graph, {0, 4}, &unreachable), "");
  EXPECT_EQ(unreachable, 0);
  EXPECT_NE(validateStarts(graph, {2}, &unreachable).find("obstacle"), std::string::npos);
  EXPECT_NE(validateStarts(graph, {15}, &unreachable).find("outside"), std::string::npos);
  EXPECT_NE(validateStarts(graph, {-1}, &unreachable).find("outside"), std::string::npos);

  const GridMap reachable = blockUnreachable(graph, {0});
  EXPECT_EQ(reachable.freeCount(), 6);
  EXPECT_TRUE(reachable.isBlocked(4));
  EXPECT_FALSE(reachable.isBlocked(0));
}

TEST(NavigationGraph, PositionsUseCellSizeAndOrigin) {
  GridMap map(4, 3);
  map.setCellSize(2.0);
  map.setOrigin(10.0, -5.0);
  const NavigationGraph graph(map);
  // Cell (row 2 = bottom, col 0) is the lower-left one: its centre is origin + half a cell.
  const auto p = graph.position(map.idOf(2, 0));
  EXPECT_DOUBLE_EQ(p.first, 11.0);
  EXPECT_DOUBLE_EQ(p.second, -4.0);
  const auto q = graph.position(map.idOf(0, 3));  // top-right
  EXPECT_DOUBLE_EQ(q.first, 10.0 + 3.5 * 2.0);
  EXPECT_DOUBLE_EQ(q.second, -5.0 + 2.5 * 2.0);
}

}  // namespace
}  // namespace swarm_coverage
