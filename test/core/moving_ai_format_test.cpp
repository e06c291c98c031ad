#include "swarm_coverage/core/moving_ai_format.h"

#include <gtest/gtest.h>

#include "common/shared_maps.h"
#include "format_test_helpers.h"

namespace swarm_coverage {
namespace {

using test::blockedCells;

const char* const kSmall = "type octile\nheight 3\nwidth 4\nmap\n.@GS\nTOW.\n....\n";

TEST(MovingAiFormat, LoadsASmallMap) {
  const GridMap map = parseMovingAi(kSmall, "s.map");
  EXPECT_EQ(map.width(), 4);
  EXPECT_EQ(map.height(), 3);
  // '@' (0,1); 'T' 'O' 'W' (1,0) (1,1) (1,2). G and S are passable.
  EXPECT_EQ(blockedCells(map), (std::vector<VertexId>{1, 4, 5, 6}));
  EXPECT_EQ(map.cellSize(), 1.0);
  EXPECT_EQ(map.originX(), 0.0);
}

TEST(MovingAiFormat, AcceptsCrlfAndNoFinalNewlineAndWidthBeforeHeight) {
  const GridMap map = parseMovingAi("type octile\r\nwidth 3\r\nheight 2\r\nmap\r\n.@.\r\n..T", "c.map");
  EXPECT_EQ(map.width(), 3);
  EXPECT_EQ(map.height(), 2);
  EXPECT_EQ(blockedCells(map), (std::vector<VertexId>{1, 5}));
}

TEST(MovingAiFormat, AcceptsBlankTrailingLines) {
  const GridMap map = parseMovingAi("type octile\nheight 1\nwidth 2\nmap\n.@\n\n\n", "c.map");
  EXPECT_EQ(blockedCells(map), (std::vector<VertexId>{1}));
}

TEST(MovingAiFormat, RejectsMissingOrGarbledHeaders) {
  EXPECT_MAP_ERROR(parseMovingAi("", "h.map"), "h.map", 1, "empty file");
  EXPECT_MAP_ERROR(parseMovingAi("..@\n...\n", "h.map"), "h.map", 1, "expected 'type octile'");
  EXPECT_MAP_ERROR(parseMovingAi("type hex\nheight 2\nwidth 2\nmap\n..\n..\n", "h.map"), "h.map", 1,
                   "unsupported map type 'hex'");
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nhieght 2\nwidth 2\nmap\n..\n..\n", "h.map"), "h.map", 2,
                   "expected 'height H'");
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 2\nheight 2\nmap\n..\n..\n", "h.map"), "h.map", 3,
                   "expected 'width W'");
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 2\nwidth two\nmap\n..\n..\n", "h.map"), "h.map", 3,
                   "not an integer");
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 2\nwidth 2\n..\n..\n", "h.map"), "h.map", 4, "expected 'map'");
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 2\nwidth 2\n", "h.map"), "h.map", 4, "missing header line 'map'");
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 2", "h.map"), "h.map", 3, "missing header line 'width W'");
}

TEST(MovingAiFormat, RejectsNonPositiveAndAbsurdSizes) {
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 2\nwidth 0\nmap\n\n\n", "z.map"), "z.map", 3, "must be positive");
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight -2\nwidth 2\nmap\n..\n..\n", "z.map"), "z.map", 2,
                   "must be positive");
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 100000\nwidth 100000\nmap\n.\n", "a.map"), "a.map", 3,
                   "too large");
  // Each side within 10000 but 10000 * 9000 > 2^26 cells.
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 10000\nwidth 9000\nmap\n.\n", "a.map"), "a.map", 3, "2^26");
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 99999999999999999999\nwidth 2\nmap\n", "a.map"), "a.map", 2,
                   "not an integer");
}

TEST(MovingAiFormat, RejectsBodiesThatDisagreeWithTheHeader) {
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 3\nwidth 2\nmap\n..\n..\n", "b.map"), "b.map", 7, "too few rows");
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 2\nwidth 2\nmap\n", "b.map"), "b.map", 5, "too few rows");
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 2\nwidth 2\nmap\n..\n..\n..\n", "b.map"), "b.map", 7,
                   "too many rows");
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 2\nwidth 3\nmap\n...\n..\n", "b.map"), "b.map", 6,
                   "has 2 characters, header says width 3");
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 2\nwidth 3\nmap\n....\n...\n", "b.map"), "b.map", 5,
                   "has 4 characters");
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 3\nwidth 3\nmap\n...\n\n...\n", "b.map"), "b.map", 6,
                   "has 0 characters");
}

TEST(MovingAiFormat, RejectsUnknownCharacters) {
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n", "u.map"), "u.map", 6,
                   "unknown character 'x' in column 2");
  EXPECT_MAP_ERROR(parseMovingAi("type octile\nheight 1\nwidth 2\nmap\n.\xff\n", "u.map"), "u.map", 5, "'\\xFF'");
}

TEST(MovingAiFormat, SavingWritesOctileDotsAndAts) {
  GridMap map(3, 2);
  map.setBlocked(1, 0, true);
  EXPECT_EQ(formatMovingAi(map, "o.map"), "type octile\nheight 2\nwidth 3\nmap\n...\n@..\n");
}

TEST(MovingAiFormat, RoundTrip) {
  const GridMap map = parseMovingAi(kSmall, "s.map");
  EXPECT_EQ(parseMovingAi(formatMovingAi(map, "o.map"), "o.map"), map);
}

// Free-cell counts of the benchmark maps, obtained independently of our parser by
//   tail -n +5 FILE | grep -o '[.GS]' | wc -l
// (the body starts at line 5; the files use only '.', '@' and 'T').
TEST(MovingAiFormat, BenchmarkMapsHaveTheRightFreeCellCounts) {
  struct Expected {
    const char* name;
    int height;
    int width;
    int free;
  };
  const Expected expected[] = {
      {"Berlin_1_256.map", 256, 256, 47540},
      {"Paris_1_256.map", 256, 256, 47240},
      {"den312d.map", 81, 65, 2445},
      {"empty-32-32.map", 32, 32, 1024},
      {"maze-32-32-2.map", 32, 32, 666},
      {"random-32-32-20.map", 32, 32, 819},
      {"random-64-64-20.map", 64, 64, 3270},
      {"room-32-32-4.map", 32, 32, 682},
      {"warehouse-20-40-10-2-2.map", 164, 340, 38756},
  };
  ASSERT_NE(testing_support::movingAiDir(), "") << "the Moving AI maps (../shared/maps/movingai) are missing";
  for (const Expected& e : expected) {
    const std::string path = testing_support::movingAiMap(e.name);
    const GridMap map = loadMap(path);
    EXPECT_EQ(map.height(), e.height) << e.name;
    EXPECT_EQ(map.width(), e.width) << e.name;
    EXPECT_EQ(map.freeCount(), e.free) << e.name;
  }
}

}  // namespace
}  // namespace swarm_coverage
