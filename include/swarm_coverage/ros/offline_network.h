/// @file offline_network.h
/// Topic names and small shared pieces of the offline network (thesis ch. 4, Fig. 4.1): kernelNode commands the
/// quadOffline robots over `quadCtrlSignal` and each robot reports on `pathCompleted`.
///
/// Protocol (the thesis code had none of it: it published once and shut down in the same tick):
/// - kernelNode re-sends every robot's current command (START, or REPLAN after a failure) every
///   ~resend_period until that robot reports COMPLETED for the command's plan_id; a robot ignores commands
///   with a plan_id below its own, ignores repeats of the one it flies, and answers a repeat of the one it has
///   completed with COMPLETED again. So neither a START sent before the robot subscribed nor a COMPLETED
///   published before kernelNode listened is lost.
/// - Heartbeat: a flying (or hovering) quadOffline publishes `quad_<i>/target` once per pose received;
///   kernelNode listens to it, so a dead controller and a dead vehicle (no more poses) both fall silent.
/// - Progress: kernelNode follows each robot's path on `quad_<i>/pose` (the vertex after the last one reached
///   counts as reached when the pose is within ~arrival_tolerance in x/y of its cell centre); those reached
///   vertices are the robot's path in the report.
#pragma once

#include <ros/time.h>

#include <cstdint>

#include "swarm_coverage/PathCompleted.h"
#include "swarm_coverage/QuadCtrlSignal.h"
#include "swarm_coverage/core/metrics.h"

namespace swarm_coverage {

/// kernelNode -> robots: START / STOP / REPLAN (QuadCtrlSignal).
constexpr const char* kCtrlSignalTopic = "quadCtrlSignal";
/// robots -> kernelNode: COMPLETED / ABORTED / FAILED (PathCompleted).
constexpr const char* kPathCompletedTopic = "pathCompleted";

/// A command for `robot` (or QuadCtrlSignal::ALL_ROBOTS), stamped `stamp`.
QuadCtrlSignal makeCtrlSignal(std::uint8_t command, int robot, std::uint32_t plan_id, const Path& path,
                              const ros::Time& stamp);

/// A report of `robot` about plan `plan_id`, stamped `stamp`.
PathCompleted makePathCompleted(int robot, std::uint32_t plan_id, std::uint8_t status, const ros::Time& stamp);

/// "START", "STOP", "REPLAN", "HOLD", "RESUME", "RETURN", "LAND" or "unknown command".
const char* commandName(std::uint8_t command);

}  // namespace swarm_coverage
