// The ground station's mission commands as QuadCtrlSignal commands (issue 14).
#include "swarm_coverage/ros/mission_command.h"

#include <gtest/gtest.h>

#include <string>

#include "swarm_coverage/QuadCtrlSignal.h"

namespace swarm_coverage {
namespace {

TEST(MissionCommand, EachNameMapsToItsSignal) {
  const struct {
    const char* name;
    std::uint8_t signal;
  } cases[] = {{"start", QuadCtrlSignal::START},
               {"hold", QuadCtrlSignal::HOLD},
               {"resume", QuadCtrlSignal::RESUME},
               {"return", QuadCtrlSignal::RETURN},
               {"land", QuadCtrlSignal::LAND}};
  for (const auto& c : cases) {
    ParsedMissionCommand parsed;
    std::string why;
    ASSERT_TRUE(parseMissionCommand(c.name, 7, 3, &parsed, &why)) << c.name << ": " << why;
    EXPECT_EQ(ctrlSignalCommand(parsed.kind), c.signal) << c.name;
    EXPECT_EQ(std::string(missionCommandName(parsed.kind)), c.name);
    EXPECT_EQ(parsed.robot, -1) << "only replan_without carries a robot";
  }
}

TEST(MissionCommand, ReplanWithoutKeepsItsRobotAndStopsIt) {
  ParsedMissionCommand parsed;
  std::string why;
  ASSERT_TRUE(parseMissionCommand("replan_without", 2, 3, &parsed, &why)) << why;
  EXPECT_EQ(parsed.kind, ParsedMissionCommand::Kind::kReplanWithout);
  EXPECT_EQ(parsed.robot, 2);
  EXPECT_EQ(ctrlSignalCommand(parsed.kind), QuadCtrlSignal::STOP);
}

TEST(MissionCommand, RefusesBadRobotAndUnknownCommand) {
  ParsedMissionCommand parsed;
  std::string why;
  EXPECT_FALSE(parseMissionCommand("replan_without", 3, 3, &parsed, &why));
  EXPECT_EQ(why, "replan_without: robot 3 is not in 0..2");
  EXPECT_FALSE(parseMissionCommand("replan_without", -1, 3, &parsed, &why));
  EXPECT_FALSE(parseMissionCommand("HOLD", 0, 3, &parsed, &why));
  EXPECT_EQ(why, "unknown command 'HOLD' (one of: start, hold, resume, return, land, replan_without)");
}

}  // namespace
}  // namespace swarm_coverage
