// The offline network's message helpers, through serialisation and without a roscore.
#include "swarm_coverage/ros/offline_network.h"

#include <gtest/gtest.h>
#include <ros/serialization.h>

#include <string>
#include <vector>

namespace swarm_coverage {
namespace {

template <class Message>
Message overTheWire(const Message& message) {
  namespace ser = ros::serialization;
  std::vector<std::uint8_t> buffer(ser::serializationLength(message));
  ser::OStream out(buffer.data(), static_cast<std::uint32_t>(buffer.size()));
  ser::serialize(out, message);
  Message back;
  ser::IStream in(buffer.data(), static_cast<std::uint32_t>(buffer.size()));
  ser::deserialize(in, back);
  return back;
}

TEST(OfflineNetwork, CtrlSignalCarriesCommandRobotPlanAndPath) {
  const ros::Time stamp(12, 500);
  const QuadCtrlSignal back =
      overTheWire(makeCtrlSignal(QuadCtrlSignal::REPLAN, 2, 7u, Path({17, 18, 34, 33, 17}), stamp));
  EXPECT_EQ(back.command, QuadCtrlSignal::REPLAN);
  EXPECT_EQ(back.robot, 2);
  EXPECT_EQ(back.plan_id, 7u);
  EXPECT_EQ(Path(back.path.begin(), back.path.end()), Path({17, 18, 34, 33, 17}));
  EXPECT_EQ(back.header.stamp, stamp);
  const QuadCtrlSignal stop =
      overTheWire(makeCtrlSignal(QuadCtrlSignal::STOP, QuadCtrlSignal::ALL_ROBOTS, 3u, {}, stamp));
  EXPECT_EQ(stop.robot, -1);
  EXPECT_TRUE(stop.path.empty());
}

TEST(OfflineNetwork, PathCompletedCarriesRobotPlanAndStatus) {
  const PathCompleted back = overTheWire(makePathCompleted(1, 4u, PathCompleted::ABORTED, ros::Time(3, 0)));
  EXPECT_EQ(back.robot, 1);
  EXPECT_EQ(back.plan_id, 4u);
  EXPECT_EQ(back.status, PathCompleted::ABORTED);
  EXPECT_EQ(back.header.stamp, ros::Time(3, 0));
}

TEST(OfflineNetwork, CommandNames) {
  EXPECT_EQ(std::string(commandName(QuadCtrlSignal::START)), "START");
  EXPECT_EQ(std::string(commandName(QuadCtrlSignal::STOP)), "STOP");
  EXPECT_EQ(std::string(commandName(QuadCtrlSignal::REPLAN)), "REPLAN");
  EXPECT_EQ(std::string(commandName(9)), "unknown command");
}

}  // namespace
}  // namespace swarm_coverage
