// The offline network's message helpers, through serialisation and without a roscore.
#include "swarm_coverage/ros/offline_network.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "message_round_trip.h"

namespace swarm_coverage {
namespace {

TEST(OfflineNetwork, CtrlSignalCarriesCommandRobotPlanAndPath) {
  const ros::Time stamp(12, 500);
  const QuadCtrlSignal back =
      throughTheWire(makeCtrlSignal(QuadCtrlSignal::REPLAN, 2, 7u, Path({17, 18, 34, 33, 17}), stamp));
  EXPECT_EQ(back.command, QuadCtrlSignal::REPLAN);
  EXPECT_EQ(back.robot, 2);
  EXPECT_EQ(back.plan_id, 7u);
  EXPECT_EQ(Path(back.path.begin(), back.path.end()), Path({17, 18, 34, 33, 17}));
  EXPECT_EQ(back.header.stamp, stamp);
  const QuadCtrlSignal stop =
      throughTheWire(makeCtrlSignal(QuadCtrlSignal::STOP, QuadCtrlSignal::ALL_ROBOTS, 3u, {}, stamp));
  EXPECT_EQ(stop.robot, -1);
  EXPECT_TRUE(stop.path.empty());
}

TEST(OfflineNetwork, PathCompletedCarriesRobotPlanAndStatus) {
  const PathCompleted back = throughTheWire(makePathCompleted(1, 4u, PathCompleted::ABORTED, ros::Time(3, 0)));
  EXPECT_EQ(back.robot, 1);
  EXPECT_EQ(back.plan_id, 4u);
  EXPECT_EQ(back.status, PathCompleted::ABORTED);
  EXPECT_EQ(back.header.stamp, ros::Time(3, 0));
}

TEST(OfflineNetwork, CommandNames) {
  EXPECT_EQ(std::string(commandName(QuadCtrlSignal::START)), "START");
  EXPECT_EQ(std::string(commandName(QuadCtrlSignal::STOP)), "STOP");
  EXPECT_EQ(std::string(commandName(QuadCtrlSignal::REPLAN)), "REPLAN");
  EXPECT_EQ(std::string(commandName(QuadCtrlSignal::HOLD)), "HOLD");
  EXPECT_EQ(std::string(commandName(QuadCtrlSignal::RESUME)), "RESUME");
  EXPECT_EQ(std::string(commandName(QuadCtrlSignal::RETURN)), "RETURN");
  EXPECT_EQ(std::string(commandName(QuadCtrlSignal::LAND)), "LAND");
  EXPECT_EQ(std::string(commandName(9)), "unknown command");
}

}  // namespace
}  // namespace swarm_coverage
