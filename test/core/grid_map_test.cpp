// GridMap: cell ids, blocking, and the metric frame (cell centres and the cell under a point).
#include "swarm_coverage/core/grid_map.h"

#include <gtest/gtest.h>

#include <limits>

namespace swarm_coverage {
namespace {

TEST(GridMap, CellAtIsTheInverseOfCellCentre) {
  GridMap map(3, 2);  // 3 wide, 2 high: row 0 is the top row, so cell 0 is at the upper left
  map.setCellSize(2.0);
  map.setOrigin(-1.0, 10.0);
  for (VertexId v = 0; v < map.cellCount(); ++v) EXPECT_EQ(map.cellAt(map.cellCenterX(v), map.cellCenterY(v)), v);
  EXPECT_EQ(map.cellAt(-1.0, 10.0), 3);  // the origin is the lower-left corner of cell (row 1, col 0)
  EXPECT_EQ(map.cellAt(0.99, 11.99), 3);
  EXPECT_EQ(map.cellAt(1.0, 12.0), 1);  // lower-left edges belong to the square: (row 0, col 1)
  EXPECT_EQ(map.cellAt(4.99, 13.99), 2);
  map.setBlocked(0, 2, true);
  EXPECT_EQ(map.cellAt(4.0, 13.0), 2);  // blocked cells are cells too
}

TEST(GridMap, CellAtOutsideTheMapIsMinusOne) {
  GridMap map(3, 2);
  EXPECT_EQ(map.cellAt(-0.01, 0.5), -1);
  EXPECT_EQ(map.cellAt(0.5, -0.01), -1);
  EXPECT_EQ(map.cellAt(3.0, 0.5), -1);
  EXPECT_EQ(map.cellAt(0.5, 2.0), -1);
  EXPECT_EQ(map.cellAt(std::numeric_limits<double>::quiet_NaN(), 0.5), -1);
  EXPECT_EQ(map.cellAt(0.5, std::numeric_limits<double>::infinity()), -1);
  EXPECT_EQ(map.cellAt(1e300, 1e300), -1);
}

}  // namespace
}  // namespace swarm_coverage
