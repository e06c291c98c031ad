// Round trips of the message converters, without a roscore (house style: grid_map's converter tests).
#include "swarm_coverage/ros/conversions.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "message_round_trip.h"

namespace swarm_coverage {
namespace {

// 3 wide, 2 high: row 0 = "0 1 0" (top), row 1 = "1 0 0" (bottom).
GridMap smallMap() {
  GridMap map(3, 2);
  map.setBlocked(0, 1, true);
  map.setBlocked(1, 0, true);
  map.setCellSize(0.5);
  map.setOrigin(-1.0, 2.0);
  return map;
}

TEST(CountUpdateConversion, RoundTripKeepsEveryField) {
  CountUpdate u;
  u.robot = 2;
  u.seq = 41;
  u.from = 7;
  u.to = 8;
  u.visit_increment = 1;
  u.edge_increment = 1;
  u.departure_increment = 1;
  u.lrta_value = 5;
  const CountUpdateStamped message = toMessage(u, ros::Time(12, 500));
  EXPECT_EQ(message.header.stamp, ros::Time(12, 500));
  EXPECT_EQ(message.robot, 2);
  EXPECT_EQ(message.seq, 41u);
  EXPECT_EQ(message.lrta_value, 5);
  EXPECT_EQ(fromMessage(message), u);
  EXPECT_EQ(fromMessage(throughTheWire(message)), u);
}

TEST(CountUpdateConversion, NoLrtaValueStaysMinusOne) {
  CountUpdate u;
  u.robot = 0;
  u.seq = 1;
  u.from = 0;
  u.to = 1;
  u.visit_increment = 1;
  EXPECT_EQ(fromMessage(throughTheWire(toMessage(u, ros::Time(1)))).lrta_value, -1);
}

TEST(OccupancyGridConversion, BottomRowComesFirst) {
  const nav_msgs::OccupancyGrid grid = toOccupancyGrid(smallMap(), "map", ros::Time(3));
  ASSERT_EQ(grid.info.width, 3u);
  ASSERT_EQ(grid.info.height, 2u);
  // data row 0 = our bottom row 1 = "1 0 0"; data row 1 = our top row 0 = "0 1 0".
  const std::vector<std::int8_t> expected = {100, 0, 0, 0, 100, 0};
  EXPECT_EQ(grid.data, expected);
  EXPECT_FLOAT_EQ(grid.info.resolution, 0.5f);
  EXPECT_DOUBLE_EQ(grid.info.origin.position.x, -1.0);
  EXPECT_DOUBLE_EQ(grid.info.origin.position.y, 2.0);
  EXPECT_DOUBLE_EQ(grid.info.origin.orientation.w, 1.0);
  EXPECT_EQ(grid.header.frame_id, "map");
}

TEST(OccupancyGridConversion, RoundTripGivesTheSameMap) {
  const GridMap map = smallMap();
  EXPECT_EQ(fromOccupancyGrid(toOccupancyGrid(map, "map", ros::Time(1))), map);
  EXPECT_EQ(fromOccupancyGrid(throughTheWire(toOccupancyGrid(map, "map", ros::Time(1)))), map);
}

TEST(OccupancyGridConversion, CellCentreOfOurRowZeroIsTheTopOfTheGrid) {
  // The centre of our cell (0, 2) must fall in OccupancyGrid cell (row height-1, col 2).
  const GridMap map = smallMap();
  const nav_msgs::OccupancyGrid grid = toOccupancyGrid(map, "map", ros::Time(1));
  const VertexId id = map.idOf(0, 2);
  const int grid_col = static_cast<int>((map.cellCenterX(id) - grid.info.origin.position.x) / grid.info.resolution);
  const int grid_row = static_cast<int>((map.cellCenterY(id) - grid.info.origin.position.y) / grid.info.resolution);
  EXPECT_EQ(grid_col, 2);
  EXPECT_EQ(grid_row, 1);
}

TEST(OccupancyGridConversion, UnknownAndHighValuesAreBlocked) {
  nav_msgs::OccupancyGrid grid;
  grid.info.width = 4;
  grid.info.height = 1;
  grid.info.resolution = 1.0f;
  grid.info.origin.orientation.w = 1.0;
  grid.data = {0, 49, 50, -1};
  const GridMap map = fromOccupancyGrid(grid);
  EXPECT_FALSE(map.isBlocked(0));
  EXPECT_FALSE(map.isBlocked(1));
  EXPECT_TRUE(map.isBlocked(2));
  EXPECT_TRUE(map.isBlocked(3));
}

TEST(OccupancyGridConversion, RefusesInconsistentGrids) {
  nav_msgs::OccupancyGrid grid = toOccupancyGrid(smallMap(), "map", ros::Time(1));
  nav_msgs::OccupancyGrid short_data = grid;
  short_data.data.pop_back();
  EXPECT_THROW(fromOccupancyGrid(short_data), std::invalid_argument);
  nav_msgs::OccupancyGrid rotated = grid;
  rotated.info.origin.orientation.z = 0.7071;
  rotated.info.origin.orientation.w = 0.7071;
  EXPECT_THROW(fromOccupancyGrid(rotated), std::invalid_argument);
  nav_msgs::OccupancyGrid flat = grid;
  flat.info.resolution = 0.0f;
  EXPECT_THROW(fromOccupancyGrid(flat), std::invalid_argument);
}

TEST(CountMapConversion, ScalesCountsAndMarksObstaclesUnknown) {
  const GridMap map = smallMap();  // free: ids 0, 2, 4, 5
  const std::vector<int> counts = {1, 0, 4, 0, 2, 0};
  const nav_msgs::OccupancyGrid grid = countsToOccupancyGrid(map, counts, 0, "map", ros::Time(1));
  // full scale = max count 4; data rows: bottom (ids 3, 4, 5), then top (ids 0, 1, 2).
  const std::vector<std::int8_t> expected = {-1, 50, 0, 25, -1, 100};
  EXPECT_EQ(grid.data, expected);
  const nav_msgs::OccupancyGrid clamped = countsToOccupancyGrid(map, counts, 2, "map", ros::Time(1));
  const std::vector<std::int8_t> expected_clamped = {-1, 100, 0, 50, -1, 100};
  EXPECT_EQ(clamped.data, expected_clamped);
  EXPECT_THROW(countsToOccupancyGrid(map, {1, 2}, 0, "map", ros::Time(1)), std::invalid_argument);
}

TEST(CountMapConversion, AllZeroCountsGiveZeros) {
  const GridMap map(2, 2);
  const nav_msgs::OccupancyGrid grid = countsToOccupancyGrid(map, {0, 0, 0, 0}, 0, "map", ros::Time(1));
  EXPECT_EQ(grid.data, std::vector<std::int8_t>(4, 0));
}

TEST(PathConversion, PosesAtCellCentres) {
  const GridMap map = smallMap();
  const nav_msgs::Path path = toPathMessage(map, {0, 3 + 1, 5}, 2.5, "world", ros::Time(7));
  ASSERT_EQ(path.poses.size(), 3u);
  EXPECT_EQ(path.header.frame_id, "world");
  // id 0 = (row 0, col 0): x = -1 + 0.25, y = 2 + (2 - 1 - 0 + 0.5) * 0.5 = 2.75.
  EXPECT_DOUBLE_EQ(path.poses[0].pose.position.x, -0.75);
  EXPECT_DOUBLE_EQ(path.poses[0].pose.position.y, 2.75);
  EXPECT_DOUBLE_EQ(path.poses[0].pose.position.z, 2.5);
  // id 5 = (row 1, col 2): x = -1 + 1.25 = 0.25, y = 2.25.
  EXPECT_DOUBLE_EQ(path.poses[2].pose.position.x, 0.25);
  EXPECT_DOUBLE_EQ(path.poses[2].pose.position.y, 2.25);
  EXPECT_EQ(path.poses[1].header.frame_id, "world");
  EXPECT_THROW(toPathMessage(map, {6}, 0.0, "map", ros::Time(1)), std::out_of_range);
}

TEST(PoseConversion, RoundTrip) {
  const Eigen::Vector3d p(1.5, -2.0, 3.25);
  const geometry_msgs::PoseStamped pose = toPoseStamped(p, "map", ros::Time(2));
  EXPECT_EQ(positionOf(throughTheWire(pose)), p);
  EXPECT_DOUBLE_EQ(pose.pose.orientation.w, 1.0);
}

TEST(PoseConversion, OrientationRoundTripAndYaw) {
  const double yaw = 2.5;  // [rad], beyond pi/2 so that atan2's quadrant matters
  const Eigen::Quaterniond heading(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  const geometry_msgs::PoseStamped pose =
      throughTheWire(toPoseStamped(Eigen::Vector3d(1, 2, 3), heading, "map", ros::Time(2)));
  EXPECT_EQ(positionOf(pose), Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(orientationOf(pose).isApprox(heading, 1e-12));
  EXPECT_NEAR(yawOf(pose), yaw, 1e-12);
  // Roll and pitch do not change the heading (ZYX Euler angles).
  const Eigen::Quaterniond tilted =
      heading * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(-0.1, Eigen::Vector3d::UnitX());
  EXPECT_NEAR(yawOf(toPoseStamped(Eigen::Vector3d::Zero(), tilted, "map", ros::Time(2))), yaw, 1e-12);
  geometry_msgs::PoseStamped unset;  // all-zero quaternion: a publisher that left the orientation out
  EXPECT_EQ(yawOf(unset), 0.0);
}

}  // namespace
}  // namespace swarm_coverage
