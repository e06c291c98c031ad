#include "swarm_coverage/offline/rectangle_tour.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "offline/plan_checker.h"
#include "swarm_coverage/offline/lower_bound.h"

namespace swarm_coverage {
namespace {

using testing_support::gridFromRows;

// Every rectangle from 2x2 to 7x6, free or inside a frame of obstacles, from every start: a closed walk from
// the start covering every cell, as long as the counting bound (|V| moves, |V| + 1 when |V| is odd).
TEST(RectangleTour, EveryRectangleAndStartGivesAnOptimalClosedCoverage) {
  int checked = 0;
  for (int rows = 2; rows <= 7; ++rows) {
    for (int cols = 2; cols <= 6; ++cols) {
      for (int frame = 0; frame <= 1; ++frame) {
        GridMap map(cols + 2 * frame, rows + 2 * frame, frame == 1);
        for (int r = 0; r < rows; ++r) {
          for (int c = 0; c < cols; ++c) map.setBlocked(r + frame, c + frame, false);
        }
        const NavigationGraph graph(map);
        for (VertexId start : graph.vertices()) {
          Path walk;
          ASSERT_TRUE(rectangleCoverageWalk(graph, start, &walk)) << rows << "x" << cols;
          ASSERT_TRUE(testing_support::isValidClosedCoverage(graph, {start}, {walk})) << rows << "x" << cols;
          const long cells = static_cast<long>(rows) * cols;
          EXPECT_EQ(pathLength(walk), cells + cells % 2) << rows << "x" << cols << " from " << start;
          EXPECT_EQ(pathLength(walk), closedWalkLowerBound(graph, {start}).value);
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, 2 * 27 * 20);
}

TEST(RectangleTour, RefusesMapsThatAreNoFullRectangle) {
  Path walk{7};
  EXPECT_FALSE(rectangleCoverageWalk(NavigationGraph(gridFromRows({"....", ".#..", "...."})), 0, &walk));
  EXPECT_FALSE(rectangleCoverageWalk(NavigationGraph(gridFromRows({"....."})), 0, &walk));  // a line
  EXPECT_FALSE(rectangleCoverageWalk(NavigationGraph(gridFromRows({"...", "..#"})), 0, &walk));
  EXPECT_EQ(walk, Path{7});  // left alone
  // Only the start's component counts: a rectangle beside an unreachable cell is fine.
  EXPECT_TRUE(rectangleCoverageWalk(NavigationGraph(gridFromRows({"..#.", "..#."})), 0, &walk));
  EXPECT_EQ(pathLength(walk), 4);
  EXPECT_THROW(rectangleCoverageWalk(NavigationGraph(gridFromRows({".#"})), 1, &walk), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
