/// @file sim_clock_node.h
/// A /clock source running faster than real time, so kinematic runs with /use_sim_time finish fast.
#pragma once

#include <ros/ros.h>

#include "swarm_coverage/ros/node_params.h"

namespace swarm_coverage {

/// Parameters: ~rate_factor (sim seconds per wall second, default 20), ~publish_rate (wall Hz of /clock
/// messages, default 100; each message advances the clock by rate_factor / publish_rate [s], so a larger
/// factor means larger steps, not more messages), ~start_time (the first clock value [s], default 1; ROS
/// treats time 0 as "no clock yet").
struct SimClockParams {
  double rate_factor = 20.0;
  double publish_rate = 100.0;
  double start_time = 1.0;

  /// @throw ParameterError unless rate_factor, publish_rate > 0 and start_time >= 0.
  static SimClockParams read(const ParameterReader& params);
};

/// Publishes rosgraph_msgs/Clock on /clock from a wall-clock timer (it never reads sim time itself).
class SimClockNode {
 public:
  /// @throw ParameterError for a bad parameter.
  explicit SimClockNode(ros::NodeHandle private_node) : SimClockNode(ros::NodeHandle(), private_node) {}
  /// `node` is the handle of the node's topics, timers and services (a nodelet's getNodeHandle(); the one-arg
  /// form uses the root namespace of the process); the parameters are read from `private_node`.
  SimClockNode(ros::NodeHandle node, ros::NodeHandle private_node);
  int exitCode() const { return 0; }

 private:
  void onTick(const ros::WallTimerEvent& event);

  SimClockParams params_;
  double step_ = 0.0;  ///< [s] of sim time per message
  double now_ = 0.0;   ///< [s]
  ros::NodeHandle node_;
  ros::Publisher clock_pub_;
  ros::WallTimer timer_;
};

}  // namespace swarm_coverage
