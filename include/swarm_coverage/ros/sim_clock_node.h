/// @file sim_clock_node.h
/// A /clock source running faster than real time, so kinematic runs with /use_sim_time finish fast.
#pragma once

#include <ros/ros.h>

#include <atomic>
#include <memory>
#include <vector>

#include "swarm_coverage/Heartbeat.h"
#include "swarm_coverage/ros/node_params.h"
#include "swarm_coverage/ros/run_lifecycle.h"
#include "swarm_coverage/sim/clock_leash.h"

namespace swarm_coverage {

/// Parameters: ~rate_factor (sim seconds per wall second, default 20), ~publish_rate (wall Hz of /clock
/// messages, default 100; each message advances the clock by rate_factor / publish_rate [s], so a larger
/// factor means larger steps, not more messages), ~start_time (the first clock value [s], default 1; ROS
/// treats time 0 as "no clock yet"), ~wait_for_run (true: the clock stands at start_time until the run's gatekeeper
/// publishes STARTED on run_state, issue 11), ~robots (0: no leash; N: the clock follows robots 0..N-1's heartbeats,
/// see SimClockNode), ~max_lead [s of sim time] (2.0; must exceed the robots' ~heartbeat_period (1.0) plus one clock
/// step), ~drop_after [s wall] (5.0: a robot silent this long no longer holds the clock).
struct SimClockParams {
  double rate_factor = 20.0;
  double publish_rate = 100.0;
  double start_time = 1.0;
  bool wait_for_run = true;
  int robots = 0;
  double max_lead = 2.0;
  double drop_after = 5.0;

  /// @throw ParameterError unless rate_factor, publish_rate, max_lead, drop_after > 0, start_time >= 0, robots >= 0.
  static SimClockParams read(const ParameterReader& params);
};

/// Publishes rosgraph_msgs/Clock on /clock from a wall-clock timer (it never reads sim time itself).
///
/// Before the run starts it publishes start_time at every tick (so every node has a valid ROS time while the clock
/// stands). With ~robots N it subscribes `quad_<i>/heartbeat` and never advances the clock beyond ~max_lead past the
/// newest heartbeat stamp of the slowest robot that is still heard (ClockLeash): on a loaded machine the clock slows
/// down to the robots' pace instead of running ahead of them, so a heartbeat timeout in sim time means a robot that
/// is really silent (failure_detector.h). A robot silent for ~drop_after wall seconds (its node died) no longer
/// holds the clock. Exits when the run ends or the master is gone (RunLifecycle).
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
  void onHeartbeat(const Heartbeat& heartbeat);
  void publish();

  SimClockParams params_;
  double step_ = 0.0;  ///< [s] of sim time per message
  double now_ = 0.0;   ///< [s]
  std::atomic<bool> running_{false};  // set by the run_state callback, which may run on another thread
  std::unique_ptr<ClockLeash> leash_;
  ros::NodeHandle node_;
  ros::Publisher clock_pub_;
  std::vector<ros::Subscriber> heartbeat_subs_;
  ros::WallTimer timer_;
  std::unique_ptr<RunLifecycle> lifecycle_;
};

}  // namespace swarm_coverage
