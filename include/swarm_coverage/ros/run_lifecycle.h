/// @file run_lifecycle.h
/// The life of a run as its nodes see it (issue 11 items 1 and 3): a run starts when its required node (the
/// gatekeeper: coverage_monitor online, kernelNode offline) has heard every robot ready, and every node of the run
/// exits within a few seconds when the run ends for any reason: the gatekeeper's ENDED on `run_state`, or a ROS
/// master that no longer answers (roslaunch interrupted while it was still starting nodes, a killed master).
#pragma once

#include <ros/ros.h>

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "swarm_coverage/Heartbeat.h"
#include "swarm_coverage/RunState.h"
#include "swarm_coverage/core/startup_gate.h"

namespace swarm_coverage {

/// Seconds [wall] between two checks of the master (ros::master::check).
constexpr double kMasterCheckPeriod = 1.0;
/// Failed master checks in a row after which a node ends (about 2 s after the master died).
constexpr int kMasterChecksToFail = 2;

/// Wall seconds a node may take to exit after its first SIGINT before SIGALRM ends it.
constexpr unsigned kInterruptDeadlineS = 5;

/// Replaces roscpp's SIGINT handler (call after the first NodeHandle, whose ros::start() installs roscpp's own): SIGINT still requests the shutdown, and it also arms an
/// alarm, so that a node that has not exited kInterruptDeadlineS seconds later is ended by SIGALRM. roscpp acts on a
/// requested shutdown only in a spinner: a node interrupted in its constructor, while it retries registering with
/// a master that is gone, would otherwise never exit (roslaunch interrupted during startup, then the master
/// killed: run_lifecycle_test saw one such quad node left).
void installInterruptDeadline();

/// Every node's view of the run: subscribes `run_state` (latched) and checks the master every kMasterCheckPeriod
/// wall seconds. Calls `on_end(why)` once, when the gatekeeper publishes ENDED or after kMasterChecksToFail failed
/// master checks; the default action is ros::shutdown() (the node's spin returns and it exits).
class RunLifecycle {
 public:
  using EndAction = std::function<void(const std::string& why)>;

  /// @param who the node's name for the log ("robot 3", "sim_clock")
  /// @param on_started called once when STARTED (or ENDED) arrives, e.g. a clock starts advancing. It is given
  /// here, before the subscription exists, because in a nodelet manager the latched STARTED of a run that started
  /// before this node was loaded is delivered on a worker thread at once, while the loading thread is still in the
  /// node's constructor (a callback set after construction was missed: the 50-robot nodelet run's clock stood still).
  RunLifecycle(ros::NodeHandle node, const std::string& who, EndAction on_end = EndAction(),
               std::function<void()> on_started = {});

  /// True once the gatekeeper has published STARTED (or ENDED).
  bool started() const { return started_; }
  bool ended() const { return ended_; }

 private:
  void onRunState(const RunState& state);
  void onMasterCheck(const ros::WallTimerEvent& event);
  void end(const std::string& why);

  std::string who_;
  EndAction on_end_;
  std::function<void()> on_started_;
  std::atomic<bool> started_{false};
  std::atomic<bool> ended_{false};
  int failed_checks_ = 0;
  ros::NodeHandle node_;
  ros::Subscriber state_sub_;
  ros::WallTimer master_timer_;
};

/// The gatekeeper's side (coverage_monitor, kernelNode): subscribes every `quad_<i>/heartbeat`, opens the
/// StartupGate when every robot has sent one with `ready` true (a heartbeat with `ready` false means "up, not ready"),
/// and publishes `run_state` (latched): WAITING at construction, STARTED when the gate opens, ENDED from end(). Polls
/// the gate every 0.1 s of wall time (the clock stands still until it opens) and calls `on_gate` once, with kOpen or
/// kTimedOut. Every heartbeat (before and after the gate) is passed to `on_heartbeat`.
class RunGatekeeper {
 public:
  using HeartbeatCallback = std::function<void(const Heartbeat& heartbeat)>;
  using GateCallback = std::function<void(StartupGate::State state)>;

  /// @param startup_timeout_s [s wall] how long to wait for the robots, from now
  RunGatekeeper(ros::NodeHandle node, int robots, double startup_timeout_s, GateCallback on_gate,
                HeartbeatCallback on_heartbeat = HeartbeatCallback());

  const StartupGate& gate() const { return gate_; }
  /// Publishes ENDED with `ended_by` (and the robots never ready when the gate timed out). Idempotent.
  void end(const std::string& ended_by);
  /// Drops the heartbeat subscriptions (the online monitor needs them for the gate only).
  void stopListening();

 private:
  void onHeartbeat(const Heartbeat& heartbeat);
  void onPoll(const ros::WallTimerEvent& event);
  void publish(std::uint8_t state, const std::string& ended_by);

  StartupGate gate_;
  GateCallback on_gate_;
  HeartbeatCallback on_heartbeat_;
  bool ended_ = false;
  ros::NodeHandle node_;
  ros::Publisher state_pub_;
  std::vector<ros::Subscriber> heartbeat_subs_;
  ros::WallTimer poll_timer_;
};

/// A robot's side (online quads, quadOffline): polls every 0.1 s of wall time. Once `is_up` is true it sends its
/// first Heartbeat on `quad_<i>/heartbeat` (latched) with `ready` false and then one every `period_s` of ROS time,
/// from a ROS-time timer: under /use_sim_time a robot that gets no CPU sends nothing, and sim_clock waits for it
/// (ClockLeash). It also beats when `period_s` of WALL time passed since its last heartbeat: while the clock is
/// held (by a slower robot, or before the run starts) no ROS-time timer fires, and without these beats every
/// waiting robot would look dead to sim_clock's wall-time drop rule (live robots taken for failed, issue 11 item 4).
/// Once `is_ready` is true too, it sends one with `ready` true at once (the gatekeeper's announcement), and `ready`
/// stays true. Every heartbeat carries `plan_id()` (offline: the plan in hand).
class RobotHeartbeat {
 public:
  /// @param period_s [s of ROS time] (> 0)
  /// @param is_up the node's own part is up (first pose, vehicle listening)
  /// @param is_ready every publisher and subscription the robot needs is connected
  /// @param plan_id the plan the robot flies (empty: 0)
  RobotHeartbeat(ros::NodeHandle node, int robot, double period_s, std::function<bool()> is_up,
                 std::function<bool()> is_ready, std::function<std::uint32_t()> plan_id = {});
  bool ready() const { return ready_; }
  /// Sends a heartbeat now (e.g. a new plan in hand), if the node is up.
  void beatNow();

 private:
  void onPoll(const ros::WallTimerEvent& event);
  void beat();

  int robot_;
  double period_s_;
  std::function<bool()> is_up_;
  std::function<bool()> is_ready_;
  std::function<std::uint32_t()> plan_id_;
  bool up_ = false;
  bool ready_ = false;
  std::uint32_t seq_ = 0;
  ros::WallTime last_beat_wall_;  ///< when the last heartbeat was sent
  ros::NodeHandle node_;
  ros::Publisher pub_;
  ros::WallTimer poll_timer_;
  ros::Timer beat_timer_;
  ros::WallTimer wall_beat_timer_;  ///< beats while the ROS clock stands still
};

}  // namespace swarm_coverage
