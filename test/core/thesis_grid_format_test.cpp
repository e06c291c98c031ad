#include "swarm_coverage/core/thesis_grid_format.h"

#include <gtest/gtest.h>

#include "format_test_helpers.h"

namespace swarm_coverage {
namespace {

using test::blockedCells;

TEST(ThesisGridFormat, LoadsTheThesisReadmeMap) {
  const GridMap map = parseThesisGrid("0 0 0 0\n0 0 1 1\n0 0 1 1\n0 0 0 0\n", "readme.txt");
  EXPECT_EQ(map.width(), 4);
  EXPECT_EQ(map.height(), 4);
  // Blocked: (1,2) (1,3) (2,2) (2,3) -> ids 6 7 10 11.
  EXPECT_EQ(blockedCells(map), (std::vector<VertexId>{6, 7, 10, 11}));
  EXPECT_EQ(map.cellSize(), 1.0);
  EXPECT_EQ(map.originX(), 0.0);
  EXPECT_EQ(map.originY(), 0.0);
}

TEST(ThesisGridFormat, AcceptsTabsTrailingSpacesCrlfAndNoFinalNewline) {
  const GridMap map = parseThesisGrid("0\t1 0  \r\n1\t0\t0\t\r\n0 0 1", "x.txt");
  EXPECT_EQ(map.width(), 3);
  EXPECT_EQ(map.height(), 3);
  EXPECT_EQ(blockedCells(map), (std::vector<VertexId>{1, 3, 8}));
}

TEST(ThesisGridFormat, TreatsALoneCarriageReturnAsALineEnd) {
  // Old Mac line ends must not merge the rows into one.
  const GridMap map = parseThesisGrid("0 1\r1 0\r", "x.txt");
  EXPECT_EQ(map.width(), 2);
  EXPECT_EQ(map.height(), 2);
  EXPECT_EQ(blockedCells(map), (std::vector<VertexId>{1, 2}));
}

TEST(ThesisGridFormat, AcceptsBlankTrailingLines) {
  const GridMap map = parseThesisGrid("1 0\n0 0\n\n  \n\r\n", "x.txt");
  EXPECT_EQ(map.height(), 2);
  EXPECT_EQ(blockedCells(map), (std::vector<VertexId>{0}));
}

TEST(ThesisGridFormat, SingleCell) {
  const GridMap map = parseThesisGrid("0", "x.txt");
  EXPECT_EQ(map.cellCount(), 1);
  EXPECT_EQ(map.freeCount(), 1);
}

TEST(ThesisGridFormat, RejectsAnEmptyFile) {
  EXPECT_MAP_ERROR(parseThesisGrid("", "e.txt"), "e.txt", 1, "empty file");
  EXPECT_MAP_ERROR(parseThesisGrid("\n \n\t\r\n", "e.txt"), "e.txt", 1, "empty file");
}

TEST(ThesisGridFormat, RejectsRaggedRowsSayingExpectedAndFound) {
  EXPECT_MAP_ERROR(parseThesisGrid("0 0 0\n0 0 0\n0 0\n", "r.txt"), "r.txt", 3, "expected 3 cells");
  EXPECT_MAP_ERROR(parseThesisGrid("0 0 0\n0 0 0\n0 0\n", "r.txt"), "r.txt", 3, "found 2");
  EXPECT_MAP_ERROR(parseThesisGrid("0 0\n0 0 0\n", "r.txt"), "r.txt", 2, "found 3");
}

TEST(ThesisGridFormat, RejectsUnknownValuesNamingTheToken) {
  EXPECT_MAP_ERROR(parseThesisGrid("0 0\n0 2\n", "v.txt"), "v.txt", 2, "'2'");
  EXPECT_MAP_ERROR(parseThesisGrid("0 0\n0 0\nx 0\n", "v.txt"), "v.txt", 3, "'x'");
  EXPECT_MAP_ERROR(parseThesisGrid("0 0\n0 01\n", "v.txt"), "v.txt", 2, "'01'");
  EXPECT_MAP_ERROR(parseThesisGrid("0 -1\n", "v.txt"), "v.txt", 1, "unknown cell value");
  EXPECT_MAP_ERROR(parseThesisGrid("0011\n", "v.txt"), "v.txt", 1, "'0011'");
  EXPECT_MAP_ERROR(parseThesisGrid("0 \x01\n", "v.txt"), "v.txt", 1, "'\\x01'");
}

TEST(ThesisGridFormat, RejectsBlankLinesBetweenRows) {
  EXPECT_MAP_ERROR(parseThesisGrid("0 0\n\n0 0\n", "b.txt"), "b.txt", 2, "blank line");
}

TEST(ThesisGridFormat, FormatWritesRowsOfZerosAndOnes) {
  GridMap map(3, 2);
  map.setBlocked(0, 1, true);
  map.setBlocked(1, 2, true);
  EXPECT_EQ(formatThesisGrid(map, "o.txt"), "0 1 0\n0 0 1\n");
}

TEST(ThesisGridFormat, RoundTrip) {
  GridMap map(5, 3);
  map.setBlocked(0, 0, true);
  map.setBlocked(2, 4, true);
  map.setBlocked(1, 2, true);
  EXPECT_EQ(parseThesisGrid(formatThesisGrid(map, "o.txt"), "o.txt"), map);
}

TEST(ThesisGridFormat, FormatRefusesAnEmptyMap) {
  EXPECT_MAP_ERROR(formatThesisGrid(GridMap(), "o.txt"), "o.txt", 0, "no cells");
}

}  // namespace
}  // namespace swarm_coverage
