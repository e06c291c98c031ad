/// @file mission_command.h
/// The ground station's mission commands (issue 14; srv/MissionCommand.srv, service `mission_command`) as the
/// QuadCtrlSignal commands the mission node (coverage monitor online, kernelNode offline) relays to the robots.
#pragma once

#include <cstdint>
#include <string>

namespace swarm_coverage {

/// The service the mission node offers to the ground station.
constexpr const char* kMissionCommandService = "mission_command";

/// One parsed MissionCommand request.
struct ParsedMissionCommand {
  enum class Kind { kStart, kHold, kResume, kReturn, kLand, kReplanWithout };
  Kind kind = Kind::kHold;
  /// kReplanWithout: the robot to leave out; -1 for the other kinds.
  int robot = -1;
};

/// Parses a request's command text ("start", "hold", "resume", "return", "land", "replan_without") and robot.
/// @return false with *why set (naming the bad command, or the robot id and the range 0..robots-1) when the
/// request is refused.
bool parseMissionCommand(const std::string& command, int robot, int robots, ParsedMissionCommand* parsed,
                         std::string* why);

/// The QuadCtrlSignal command broadcast for a kind: START, HOLD, RESUME, RETURN, LAND; STOP for kReplanWithout
/// (sent to the left-out robot only).
std::uint8_t ctrlSignalCommand(ParsedMissionCommand::Kind kind);

/// "start", "hold", ... (the request's text).
const char* missionCommandName(ParsedMissionCommand::Kind kind);

}  // namespace swarm_coverage
