#include "swarm_coverage/core/adjacency_graph_format.h"

#include <gtest/gtest.h>

#include "format_test_helpers.h"
#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {
namespace {

using test::blockedCells;

// The 3x3 grid        vertices in id order: v0 (0,0) v1 (0,1) v2 (1,0) v3 (1,1) v4 (1,2)
//   0 0 1             edges: 0-1 0-2 1-3 2-3 3-4
//   0 0 0
//   1 1 1
const char* const kAdj = "0 1 1 0 0\n1 0 0 1 0\n1 0 0 1 0\n0 1 1 0 1\n0 0 0 1 0\n";
const char* const kPos = "size 3 3\n0 0\n0 1\n1 0\n1 1\n1 2\n";

GridMap parse(const std::string& adj, const std::string& pos) {
  return parseAdjacencyGraph(adj, pos, "g.adj", "g.pos");
}

TEST(AdjacencyGraphFormat, LoadsTheGridWithItsSizeHeader) {
  const GridMap map = parse(kAdj, kPos);
  EXPECT_EQ(map.width(), 3);
  EXPECT_EQ(map.height(), 3);
  EXPECT_EQ(blockedCells(map), (std::vector<VertexId>{2, 6, 7, 8}));
  EXPECT_EQ(map.cellSize(), 1.0);
}

TEST(AdjacencyGraphFormat, WithoutHeaderTheSizeIsTheBoundingBoxOfThePositions) {
  const GridMap map = parse("0 1 1 0 0\r\n1 0 0 1 0\r\n1 0 0 1 0\r\n0 1 1 0 1\r\n0 0 0 1 0",
                            "0 0\r\n0 1  \r\n1 0\r\n1 1\r\n1 2\r\n\r\n");
  EXPECT_EQ(map.width(), 3);
  EXPECT_EQ(map.height(), 2);
  EXPECT_EQ(blockedCells(map), (std::vector<VertexId>{2}));
}

TEST(AdjacencyGraphFormat, VertexOrderInTheFilesIsFree) {
  // The same graph with the vertices listed as v4 v3 v2 v1 v0.
  const GridMap map =
      parse("0 1 0 0 0\n1 0 1 1 0\n0 1 0 0 1\n0 1 0 0 1\n0 0 1 1 0\n", "size 3 3\n1 2\n1 1\n1 0\n0 1\n0 0\n");
  EXPECT_EQ(map, parse(kAdj, kPos));
}

TEST(AdjacencyGraphFormat, RejectsMalformedMatrices) {
  EXPECT_MAP_ERROR(parse("", kPos), "g.adj", 1, "empty adjacency matrix");
  EXPECT_MAP_ERROR(parse("0 1 1 0 0\n1 0 0 1 0\n1 0 0 1\n0 1 1 0 1\n0 0 0 1 0\n", kPos), "g.adj", 3,
                   "non-square matrix: expected 5 values per row");
  EXPECT_MAP_ERROR(parse("0 1 1 0 0\n1 0 0 1 0\n1 0 0 1 0\n0 1 1 0 1\n", kPos), "g.adj", 1, "non-square");
  EXPECT_MAP_ERROR(parse("0 1\n1 0\n0 0\n", "0 0\n0 1\n"), "g.adj", 3, "non-square matrix: more than 2 rows");
  EXPECT_MAP_ERROR(parse("0 1 1 0 0\n1 0 0 1 0\n\n1 0 0 1 0\n0 1 1 0 1\n0 0 0 1 0\n", kPos), "g.adj", 3, "blank line");
  EXPECT_MAP_ERROR(parse("0 1 1 0 0\n1 0 0 1 0\n1 0 0 2 0\n0 1 1 0 1\n0 0 0 1 0\n", kPos), "g.adj", 3,
                   "bad matrix value '2'");
  EXPECT_MAP_ERROR(parse("0 1 1 0 0\n1 0 0 1 0\n1 0 0 1 0\n0 1 1 0 1\n0 0 0 1 x\n", kPos), "g.adj", 5, "'x'");
}

TEST(AdjacencyGraphFormat, RejectsAsymmetryAndSelfLoops) {
  EXPECT_MAP_ERROR(parse("0 1 1 0 0\n1 0 0 1 0\n1 0 0 1 0\n0 1 1 0 1\n0 0 0 0 0\n", kPos), "g.adj", 4,
                   "asymmetric matrix: entry (3, 4) is 1 but (4, 3) is 0");
  EXPECT_MAP_ERROR(parse("0 1 1 0 0\n1 1 0 1 0\n1 0 0 1 0\n0 1 1 0 1\n0 0 0 1 0\n", kPos), "g.adj", 2,
                   "nonzero diagonal");
}

TEST(AdjacencyGraphFormat, RejectsBadPositions) {
  EXPECT_MAP_ERROR(parse(kAdj, "size 3 3\n0 0\n0 1\n1 0\n1 1\n"), "g.pos", 6, "position count 4 != 5");
  EXPECT_MAP_ERROR(parse(kAdj, ""), "g.pos", 1, "position count 0 != 5");
  EXPECT_MAP_ERROR(parse(kAdj, "size 3 3\n0 0\n0 1\n1 0\n1 1\n1 2\n2 2\n"), "g.pos", 7, "position count 6 != 5");
  EXPECT_MAP_ERROR(parse(kAdj, "size 3 3\n0 0\n0 1\n1 0\n1 1\n0 1\n"), "g.pos", 6,
                   "duplicate position: vertex 4 (row 0, col 1) is also the cell of vertex 1");
  EXPECT_MAP_ERROR(parse(kAdj, "size 3 3\n0 0\n0 1\n1 0\n1 1\n1 -2\n"), "g.pos", 6, "negative position");
  EXPECT_MAP_ERROR(parse(kAdj, "size 2 2\n0 0\n0 1\n1 0\n1 1\n1 2\n"), "g.pos", 6, "outside the 2x2 grid");
  EXPECT_MAP_ERROR(parse(kAdj, "0 0\n0 1\n1 0\n1 1\n1 20000\n"), "g.pos", 5, "out of range");
  EXPECT_MAP_ERROR(parse(kAdj, "size 3 3\n0 0\n0 1\n1 zero\n1 1\n1 2\n"), "g.pos", 4, "bad col 'zero'");
  EXPECT_MAP_ERROR(parse(kAdj, "size 3 3\n0 0\n0 1\n1\n1 1\n1 2\n"), "g.pos", 4, "expected 'row col'");
  EXPECT_MAP_ERROR(parse(kAdj, "size 3\n0 0\n0 1\n1 0\n1 1\n1 2\n"), "g.pos", 1, "expected 'size H W'");
  EXPECT_MAP_ERROR(parse(kAdj, "size 3 -3\n0 0\n0 1\n1 0\n1 1\n1 2\n"), "g.pos", 1, "must be positive");
  EXPECT_MAP_ERROR(parse(kAdj, "size 10000 10000\n0 0\n0 1\n1 0\n1 1\n1 2\n"), "g.pos", 1, "too large");
}

TEST(AdjacencyGraphFormat, RejectsGraphsThatAreNotThe4ConnectedGridGraph) {
  // Edge 0-4: (0,0) and (1,2) are not 4-neighbours.
  EXPECT_MAP_ERROR(parse("0 1 1 0 1\n1 0 0 1 0\n1 0 0 1 0\n0 1 1 0 1\n1 0 0 1 0\n", kPos), "g.adj", 1,
                   "not 4-neighbours: the adjacency graph must be the 4-connected grid graph");
  // Edge 0-2 missing: (0,0) and (1,0) are 4-neighbours.
  EXPECT_MAP_ERROR(parse("0 1 0 0 0\n1 0 0 1 0\n0 0 0 1 0\n0 1 1 0 1\n0 0 0 1 0\n", kPos), "g.adj", 1,
                   "are 4-neighbours but not joined by an edge: the adjacency graph must be the 4-connected grid");
  // A diagonal edge 1-2: (0,1) and (1,0).
  EXPECT_MAP_ERROR(parse("0 1 1 0 0\n1 0 1 1 0\n1 1 0 1 0\n0 1 1 0 1\n0 0 0 1 0\n", kPos), "g.adj", 2,
                   "not 4-neighbours");
}

TEST(AdjacencyGraphFormat, FormatWritesTheNavigationGraph) {
  GridMap map(3, 3, true);
  for (VertexId id : {0, 1, 3, 4, 5}) map.setBlocked(id, false);
  EXPECT_EQ(formatAdjacencyMatrix(map, "o.adj"), kAdj);
  EXPECT_EQ(formatPositions(map, "o.pos"), kPos);
}

TEST(AdjacencyGraphFormat, RoundTripKeepsTheFreeCellsAndTheSize) {
  GridMap map(4, 3);
  map.setBlocked(0, 0, true);
  map.setBlocked(1, 2, true);
  map.setBlocked(2, 3, true);
  const GridMap back = parse(formatAdjacencyMatrix(map, "o.adj"), formatPositions(map, "o.pos"));
  EXPECT_EQ(back, map);
  EXPECT_EQ(NavigationGraph(back).edgeCount(), NavigationGraph(map).edgeCount());
}

TEST(AdjacencyGraphFormat, FormatRefusesLargeAndEmptyMaps) {
  EXPECT_MAP_ERROR(formatAdjacencyMatrix(GridMap(101, 100), "big.adj"), "big.adj", 0,
                   "10100 free cells; the adjacency matrix format is dense");
  EXPECT_NO_THROW(formatAdjacencyMatrix(GridMap(100, 100), "ok.adj").size());
  EXPECT_MAP_ERROR(formatAdjacencyMatrix(GridMap(2, 2, true), "e.adj"), "e.adj", 0, "without free cells");
  EXPECT_MAP_ERROR(formatPositions(GridMap(2, 2, true), "e.pos"), "e.pos", 0, "without free cells");
}

}  // namespace
}  // namespace swarm_coverage
