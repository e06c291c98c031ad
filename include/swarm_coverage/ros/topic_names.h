/// @file topic_names.h
/// The topic names of the coverage network (interfaces.md, "ROS names"; thesis Figs. 3.1, 4.1). Names are
/// relative, so a whole swarm can be pushed into a namespace; the launch files start every node in the root one.
#pragma once

#include <string>

namespace swarm_coverage {

/// The count updates shared by every online robot (thesis Fig. 3.1).
constexpr const char* kUpdateTopic = "updateLRTACount";
/// The coverage monitor's outputs.
constexpr const char* kCoverageTopic = "coverage";
constexpr const char* kCountMapTopic = "count_map";

/// `quad_<i>/target`: the point vehicle i flies to (the thesis's manipulating sphere).
inline std::string targetTopic(int robot) { return "quad_" + std::to_string(robot) + "/target"; }
/// `quad_<i>/pose`: where vehicle i is.
inline std::string poseTopic(int robot) { return "quad_" + std::to_string(robot) + "/pose"; }
/// Every vehicle's pose of one simulator step (SwarmPoses, bullet_sim -> the swarm host OnlineQuads; issue 11).
constexpr const char* kSwarmPosesTopic = "swarm_poses";
/// Several robots' targets in one message (SwarmTargets, OnlineQuads -> bullet_sim; issue 11).
constexpr const char* kSwarmTargetsTopic = "swarm_targets";
/// `quad_<i>/dropped_updates`: how many updates of other robots robot i's node dropped (message-loss fault).
inline std::string droppedUpdatesTopic(int robot) { return "quad_" + std::to_string(robot) + "/dropped_updates"; }
/// `quad_<i>/trail`: robot i's walk so far (coverage monitor).
inline std::string trailTopic(int robot) { return "quad_" + std::to_string(robot) + "/trail"; }
/// `quad_<i>/heartbeat`: robot i's readiness, then its heartbeats (Heartbeat, latched; issue 11).
inline std::string heartbeatTopic(int robot) { return "quad_" + std::to_string(robot) + "/heartbeat"; }
/// The run's state (RunState, latched): WAITING, STARTED, ENDED, from the run's required node (issue 11).
constexpr const char* kRunStateTopic = "run_state";

}  // namespace swarm_coverage
