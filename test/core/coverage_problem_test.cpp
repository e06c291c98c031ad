// The one coverage-problem loader of the CLI and the nodes: starts, the default start, unreachable cells.
#include "swarm_coverage/core/coverage_problem.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "swarm_coverage/core/map_io.h"

namespace swarm_coverage {
namespace {

// 5 x 1:  . # . . #   (cell 0 cut off from cells 2-3 by the wall at 1)
NavigationGraph corridorWithAWall() {
  GridMap map(5, 1);
  map.setBlocked(1, true);
  map.setBlocked(4, true);
  return NavigationGraph(map);
}

CoverageProblemError::Reason reasonOf(const std::vector<VertexId>& listed, int robots, bool allow) {
  try {
    makeCoverageProblem(corridorWithAWall(), listed, robots, allow);
  } catch (const CoverageProblemError& e) {
    return e.reason();
  }
  ADD_FAILURE() << "no CoverageProblemError";
  return CoverageProblemError::Reason::kNoFreeCell;
}

TEST(CoverageProblem, ListedStartsOneForAllOrOnePerRobot) {
  const NavigationGraph g = corridorWithAWall();
  EXPECT_EQ(settleStarts(g, {2}, 3), (std::vector<VertexId>{2, 2, 2}));
  EXPECT_EQ(settleStarts(g, {3, 2}, 2), (std::vector<VertexId>{3, 2}));
  EXPECT_EQ(reasonOf({2, 3}, 3, true), CoverageProblemError::Reason::kStartCount);
  EXPECT_EQ(reasonOf({1}, 1, true), CoverageProblemError::Reason::kBadStart);  // on the wall
  EXPECT_EQ(reasonOf({5}, 1, true), CoverageProblemError::Reason::kBadStart);  // outside the grid
  EXPECT_THROW(settleStarts(g, {}, 0), std::invalid_argument);
}

TEST(CoverageProblem, DefaultStartIsTheFirstFreeCellUnlessAChooserIsGiven) {
  const NavigationGraph g = corridorWithAWall();
  EXPECT_EQ(settleStarts(g, {}, 2), (std::vector<VertexId>{0, 0}));
  const StartChooser last = [](const NavigationGraph& graph, int robots) {
    return std::vector<VertexId>(static_cast<std::size_t>(robots), graph.vertices().back());
  };
  EXPECT_EQ(settleStarts(g, {}, 2, last), (std::vector<VertexId>{3, 3}));
  EXPECT_EQ(settleStarts(g, {2}, 1, last), (std::vector<VertexId>{2}));  // a listed start wins
}

TEST(CoverageProblem, UnreachableCellsAreRefusedOrBlocked) {
  try {
    makeCoverageProblem(corridorWithAWall(), {2}, 1, false);
    FAIL() << "unreachable cell 0 was accepted";
  } catch (const CoverageProblemError& e) {
    EXPECT_EQ(e.reason(), CoverageProblemError::Reason::kUnreachable);
    EXPECT_EQ(e.unreachableCells(), 1);
    EXPECT_EQ(e.freeCells(), 3);
  }
  const CoverageProblem p = makeCoverageProblem(corridorWithAWall(), {2}, 1, true);
  EXPECT_EQ(p.free_cells, 3);
  EXPECT_EQ(p.unreachable_cells, 1);
  EXPECT_EQ(p.graph.vertexCount(), 2);  // cells 2 and 3
  EXPECT_TRUE(p.graph.map().isBlocked(0));
  EXPECT_EQ(p.starts, (std::vector<VertexId>{2}));
}

TEST(CoverageProblem, AMapWithoutFreeCellsIsRefused) {
  GridMap map(2, 1);
  map.setBlocked(0, true);
  map.setBlocked(1, true);
  try {
    makeCoverageProblem(NavigationGraph(map), {0}, 1, true);
    FAIL() << "a map without free cells was accepted";
  } catch (const CoverageProblemError& e) {
    EXPECT_EQ(e.reason(), CoverageProblemError::Reason::kNoFreeCell);
  }
}

TEST(CoverageProblem, LoadingReportsTheMapFile) {
  EXPECT_THROW(loadCoverageProblem("/nonexistent/map.txt", {}, 1, false), MapFormatError);
  const CoverageProblem p = loadCoverageProblem(SWARM_COVERAGE_SOURCE_DIR "/maps/city_20x20.txt", {}, 2, true);
  ASSERT_EQ(p.starts.size(), 2u);
  EXPECT_EQ(p.starts[0], p.starts[1]);
  EXPECT_EQ(p.graph.vertexCount() + p.unreachable_cells, p.free_cells);
}

}  // namespace
}  // namespace swarm_coverage
