#include "swarm_coverage/ros/mission_command.h"

#include <array>
#include <utility>

#include "swarm_coverage/QuadCtrlSignal.h"

namespace swarm_coverage {
namespace {

using Kind = ParsedMissionCommand::Kind;
const std::array<std::pair<const char*, Kind>, 6> kNames = {{{"start", Kind::kStart},
                                                             {"hold", Kind::kHold},
                                                             {"resume", Kind::kResume},
                                                             {"return", Kind::kReturn},
                                                             {"land", Kind::kLand},
                                                             {"replan_without", Kind::kReplanWithout}}};

}  // namespace

bool parseMissionCommand(const std::string& command, int robot, int robots, ParsedMissionCommand* parsed,
                         std::string* why) {
  for (const auto& entry : kNames) {
    if (command != entry.first) continue;
    parsed->kind = entry.second;
    parsed->robot = -1;
    if (entry.second != Kind::kReplanWithout) return true;
    if (robot < 0 || robot >= robots) {
      *why = "replan_without: robot " + std::to_string(robot) + " is not in 0.." + std::to_string(robots - 1);
      return false;
    }
    parsed->robot = robot;
    return true;
  }
  *why = "unknown command '" + command + "' (one of: start, hold, resume, return, land, replan_without)";
  return false;
}

std::uint8_t ctrlSignalCommand(ParsedMissionCommand::Kind kind) {
  switch (kind) {
    case Kind::kStart:
      return QuadCtrlSignal::START;
    case Kind::kHold:
      return QuadCtrlSignal::HOLD;
    case Kind::kResume:
      return QuadCtrlSignal::RESUME;
    case Kind::kReturn:
      return QuadCtrlSignal::RETURN;
    case Kind::kLand:
      return QuadCtrlSignal::LAND;
    case Kind::kReplanWithout:
      return QuadCtrlSignal::STOP;
  }
  return QuadCtrlSignal::STOP;
}

const char* missionCommandName(ParsedMissionCommand::Kind kind) {
  for (const auto& entry : kNames)
    if (entry.second == kind) return entry.first;
  return "unknown";
}

}  // namespace swarm_coverage
