/// @file sim_report.h
/// The simulator's part of a run's result JSON (interfaces.md: "sim", "images"), shared by the two nodes that
/// end a run: coverage_monitor (online) and kernelNode (offline).
#pragma once

#include <string>

#include "swarm_coverage/core/coverage_report.h"

namespace swarm_coverage {

/// What the node ending a run measured itself: used as the "sim" figures when no simulator service answers.
struct OwnSimFigures {
  std::string kind;          ///< "kinematic", "bullet", ...
  double sim_time_s = 0.0;   ///< ROS time from the start of the run to its end [s]
  double wall_time_s = 0.0;  ///< wall time of the same interval [s]
};

/// Sets the report's "sim" section (SimFigures: kind, sim_time_s, wall_time_s, real_time_factor, collisions). If
/// `service` is not empty it names the simulator's FinishSim service (bullet_sim's "finish_sim"): the simulator is
/// stopped through it (waiting up to 5 s wall for the service) and its own figures are written, with "images" (the
/// pictures' paths) and, if rendering failed, "images_error". If it does not answer, `own` is written, the call
/// is logged as an error by `node_name`, and "images_error" says so. Needs an initialised ROS node.
void addSimulatorToReport(const std::string& service, const OwnSimFigures& own, const char* node_name,
                          CoverageReport* report);

}  // namespace swarm_coverage
