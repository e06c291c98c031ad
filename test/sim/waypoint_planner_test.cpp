#include "swarm_coverage/sim/waypoint_planner.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace swarm_coverage {
namespace {

// 4 x 2 map, cell 2 m, origin (10, 20); cell 5 (row 1, col 1) blocked.
//   row 0: 0 1 2 3
//   row 1: 4 X 6 7
GridMap smallMap() {
  GridMap map(4, 2);
  map.setCellSize(2.0);
  map.setOrigin(10.0, 20.0);
  map.setBlocked(1, 1, true);
  return map;
}

TEST(WaypointPlanner, VertexTargetIsTheCellCentreAtFlightHeight) {
  const GridMap map = smallMap();
  const WaypointPlanner planner(map, 3.5);
  EXPECT_TRUE(planner.vertexPosition(0).isApprox(Eigen::Vector3d(11.0, 23.0, 3.5)));
  EXPECT_TRUE(planner.vertexPosition(7).isApprox(Eigen::Vector3d(17.0, 21.0, 3.5)));
  EXPECT_THROW(planner.vertexPosition(8), std::out_of_range);
  EXPECT_THROW(planner.vertexPosition(-1), std::out_of_range);
}

TEST(WaypointPlanner, RejectsBlockedVerticesAndBadParameters) {
  const GridMap map = smallMap();
  WaypointPlanner planner(map, 3.0);
  EXPECT_THROW(planner.setTargetVertex(5, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(planner.setTargetVertex(9, Eigen::Vector3d::Zero()), std::out_of_range);
  WaypointPlannerParams bad;
  bad.crit_dist = 0.0;
  EXPECT_THROW(WaypointPlanner(map, 3.0, bad), std::invalid_argument);
  bad = WaypointPlannerParams();
  bad.reach_threshold = -1.0;
  EXPECT_THROW(WaypointPlanner(map, 3.0, bad), std::invalid_argument);
}

TEST(WaypointPlanner, NearTargetIsSentWhole) {
  const GridMap map = smallMap();
  WaypointPlanner planner(map, 3.0);  // CRIT_DIST 1.5
  const Eigen::Vector3d from(11.0, 23.0 - 1.4, 3.0);
  planner.setTargetVertex(0, from);
  EXPECT_TRUE(planner.subTargets().empty());
  EXPECT_TRUE(planner.command().isApprox(planner.vertexPosition(0)));
  EXPECT_EQ(planner.targetVertex(), 0);
  EXPECT_FALSE(planner.targetReached());
}

TEST(WaypointPlanner, FarTargetIsSplitIntoEqualStepsNoLongerThanCritDist) {
  const GridMap map = smallMap();
  WaypointPlanner planner(map, 3.0);            // CRIT_DIST 1.5
  const Eigen::Vector3d from(11.0, 23.0, 3.0);  // cell 0
  planner.setTargetVertex(3, from);             // cell 3: 6 m east -> 4 steps of 1.5 m
  ASSERT_EQ(planner.subTargets().size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_TRUE(planner.subTargets()[k].isApprox(Eigen::Vector3d(11.0 + 1.5 * (k + 1), 23.0, 3.0))) << k;
  }
  EXPECT_TRUE(planner.subTargets().back().isApprox(planner.target()));

  // 5 m -> ceil(5 / 1.5) = 4 steps of 1.25 m.
  planner.setTarget(from + Eigen::Vector3d(3.0, 4.0, 0.0), from);
  ASSERT_EQ(planner.subTargets().size(), 4u);
  EXPECT_NEAR((planner.subTargets()[0] - from).norm(), 1.25, 1e-12);
  EXPECT_NEAR((planner.subTargets()[2] - planner.subTargets()[1]).norm(), 1.25, 1e-12);
}

TEST(WaypointPlanner, SubTargetsAdvanceOnSubDistAndTargetIsReachedOnDist) {
  const GridMap map = smallMap();
  WaypointPlanner planner(map, 3.0);  // sub reach 0.5, reach 0.2
  const Eigen::Vector3d from(11.0, 23.0, 3.0);
  planner.setTargetVertex(3, from);  // sub-targets at x = 12.5, 14, 15.5, 17
  EXPECT_EQ(planner.currentSubTarget(), 0);
  EXPECT_FALSE(planner.update(Eigen::Vector3d(11.9, 23.0, 3.0)));  // subDist 0.6: not yet
  EXPECT_EQ(planner.currentSubTarget(), 0);
  EXPECT_FALSE(planner.update(Eigen::Vector3d(12.1, 23.0, 3.0)));  // subDist 0.4: next
  EXPECT_EQ(planner.currentSubTarget(), 1);
  EXPECT_TRUE(planner.command().isApprox(Eigen::Vector3d(14.0, 23.0, 3.0)));
  planner.update(Eigen::Vector3d(13.8, 23.0, 3.0));
  planner.update(Eigen::Vector3d(15.3, 23.0, 3.0));
  EXPECT_EQ(planner.currentSubTarget(), 3);
  EXPECT_TRUE(planner.command().isApprox(planner.target()));
  EXPECT_FALSE(planner.update(Eigen::Vector3d(16.7, 23.0, 3.0)));  // dist 0.3 >= reach threshold 0.2
  EXPECT_TRUE(planner.update(Eigen::Vector3d(16.9, 23.0, 3.05)));  // dist 0.11
  EXPECT_TRUE(planner.targetReached());
  EXPECT_TRUE(planner.update(Eigen::Vector3d(16.0, 23.0, 3.0)));  // stays reached until a new target
}

TEST(WaypointPlanner, FieldModeSendsFarTargetsWhole) {
  const GridMap map = smallMap();
  WaypointPlannerParams params;
  params.mode = ControlMode::kField;
  WaypointPlanner planner(map, 3.0, params);
  planner.setTargetVertex(3, Eigen::Vector3d(11.0, 23.0, 3.0));
  EXPECT_TRUE(planner.subTargets().empty());
  EXPECT_TRUE(planner.command().isApprox(planner.vertexPosition(3)));
}

TEST(WaypointPlanner, HoldsThePositionBeforeAnyTarget) {
  const GridMap map = smallMap();
  WaypointPlanner planner(map, 3.0);
  EXPECT_FALSE(planner.hasTarget());
  EXPECT_FALSE(planner.update(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE(planner.command().isApprox(Eigen::Vector3d(1, 2, 3)));
}

}  // namespace
}  // namespace swarm_coverage
