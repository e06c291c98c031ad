#include "swarm_coverage/offline/walk_splice.h"

#include <gtest/gtest.h>

#include <set>

#include "offline/plan_checker.h"

namespace swarm_coverage {
namespace {

using testing_support::areClosedWalks;
using testing_support::gridFromRows;

/// The closed walk round the 2x2 block whose top-left cell is (row, col) of a map `width` cells wide.
Path blockCycle(int width, int row, int col) {
  const VertexId a = row * width + col;
  return {a, a + 1, a + 1 + width, a + width, a};
}

std::set<VertexId> cellsOf(const Path& walk) { return std::set<VertexId>(walk.begin(), walk.end()); }

TEST(SpliceClosedWalk, ParallelMovesJoinTwoCyclesAtNoCost) {
  const NavigationGraph graph(gridFromRows({"....", "...."}));
  Path walk = blockCycle(4, 0, 0);
  EXPECT_EQ(spliceClosedWalk(graph, blockCycle(4, 0, 2), &walk), 0);
  EXPECT_EQ(pathLength(walk), 8);  // a Hamiltonian cycle of the 2x4 grid
  EXPECT_EQ(walk.front(), 0);
  EXPECT_TRUE(areClosedWalks(graph, {0}, {walk}));
  EXPECT_EQ(cellsOf(walk).size(), 8u);
}

TEST(SpliceClosedWalk, ACellThatOnlyTouchesCostsTwoMoves) {
  const NavigationGraph graph(gridFromRows({"...", "..#"}));
  Path walk = blockCycle(3, 0, 0);
  EXPECT_EQ(spliceClosedWalk(graph, {2}, &walk), 2);
  EXPECT_EQ(pathLength(walk), 6);
  EXPECT_TRUE(areClosedWalks(graph, {0}, {walk}));
  EXPECT_EQ(cellsOf(walk).size(), 5u);

  // A one-cell walk is entered from the piece's side the same way.
  Path single{2};
  EXPECT_EQ(spliceClosedWalk(graph, blockCycle(3, 0, 0), &single), 2);
  EXPECT_EQ(pathLength(single), 6);
  EXPECT_TRUE(areClosedWalks(graph, {2}, {single}));
}

TEST(SpliceClosedWalk, WalksThatDoNotTouchAreLeftAlone) {
  const NavigationGraph graph(gridFromRows({"..#..", "..#.."}));
  Path walk = blockCycle(5, 0, 0);
  const Path before = walk;
  EXPECT_EQ(spliceClosedWalk(graph, blockCycle(5, 0, 3), &walk), -1);
  EXPECT_EQ(walk, before);
}

TEST(JoinClosedWalks, NineBlocksBecomeOneHamiltonianCycle) {
  // Spanning-tree coverage in miniature: 2x2 blocks on a free 6x6 grid, joined one at a time. Each block's side
  // towards an unjoined neighbour is still a move of the joined walk, so every splice is free.
  const NavigationGraph graph(gridFromRows({"......", "......", "......", "......", "......", "......"}));
  Path walk = blockCycle(6, 2, 2);  // the middle block
  std::vector<Path> pieces;
  for (int r = 0; r < 6; r += 2) {
    for (int c = 0; c < 6; c += 2) {
      if (r != 2 || c != 2) pieces.push_back(blockCycle(6, r, c));
    }
  }
  EXPECT_EQ(joinClosedWalks(graph, pieces, &walk), 0);
  EXPECT_EQ(pathLength(walk), 36);
  EXPECT_EQ(walk.front(), 2 * 6 + 2);
  EXPECT_TRUE(areClosedWalks(graph, {2 * 6 + 2}, {walk}));
  EXPECT_EQ(cellsOf(walk).size(), 36u);
}

TEST(JoinClosedWalks, ReportsAPieceThatTouchesNothing) {
  const NavigationGraph graph(gridFromRows({"..#..", "..#.."}));
  Path walk = blockCycle(5, 0, 0);
  EXPECT_EQ(joinClosedWalks(graph, {blockCycle(5, 0, 3)}, &walk), -1);
}

}  // namespace
}  // namespace swarm_coverage
