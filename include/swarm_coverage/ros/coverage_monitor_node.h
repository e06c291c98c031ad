/// @file coverage_monitor_node.h
/// The observer of an online run: true counts, live coverage for rviz, the result JSON at the end, and the
/// end of the run (the robots never stop the launch themselves).
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>

#include <memory>
#include <string>
#include <vector>

#include "swarm_coverage/CountUpdateStamped.h"
#include "swarm_coverage/FieldVehicleState.h"
#include "swarm_coverage/MissionCommand.h"
#include "swarm_coverage/SwarmPoses.h"
#include "swarm_coverage/core/coverage_report.h"
#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/online/coverage_tracker.h"
#include "swarm_coverage/ros/node_params.h"
#include "swarm_coverage/ros/run_lifecycle.h"

namespace swarm_coverage {

/// Exit code of a monitor whose report says the coverage is incomplete (timeout, robots that did not arrive).
constexpr int kExitTimeout = 3;
/// Exit code when the report cannot be written.
constexpr int kExitReportFailed = 1;

/// Parameters: ~map, ~robots, ~report (the result JSON path) required; ~starts (as the quad nodes),
/// ~min_visits (1), ~algorithm (name written to the report, default "online"), ~timeout [s of ROS time]
/// (default 600; 0 = none), ~arrival_tolerance [m] (0.3: a robot has arrived at its last vertex when its pose is
/// this close in x/y), ~arrival_timeout [s of ROS time] (30: how long to wait for arrivals once the counts are
/// complete), ~publish_rate [Hz of ROS time] (2: coverage, count_map and trails), ~sim_kind (written
/// as "sim"."kind", default "kinematic"), ~frame_id ("map"), ~allow_unreachable (false), ~sim_service (empty;
/// else the FinishSim service of the simulator, e.g. bullet_sim's "finish_sim": at the end the monitor calls it
/// (waiting up to 5 s wall for it) and writes the simulator's "sim" figures and its "images" list),
/// ~startup_timeout [s wall] (120: how long the startup gate waits for every robot, see below); ~swarm_poses (false:
/// the poses come on every `quad_<i>/pose`; true: from `swarm_poses` (SwarmPoses, bullet_sim's one message per step,
/// issue 11 item 5) instead).
struct CoverageMonitorParams {
  std::string map_file;
  int robots = 1;
  std::string report_file;
  std::string starts_text;
  int min_visits = 1;
  std::string algorithm = "online";
  double timeout = 600.0;
  double arrival_tolerance = 0.3;
  double arrival_timeout = 30.0;
  double publish_rate = 2.0;
  std::string sim_kind = "kinematic";
  std::string frame_id = "map";
  bool allow_unreachable = false;
  std::string sim_service;
  double startup_timeout = 120.0;
  bool swarm_poses = false;

  /// @throw ParameterError for a missing or bad parameter.
  static CoverageMonitorParams read(const ParameterReader& params);
};

/// Subscribes `updateLRTACount` and every `quad_<i>/pose`; publishes (latched) `coverage` (std_msgs/Float32,
/// the fraction of free cells visited >= min_visits times), `count_map` (nav_msgs/OccupancyGrid of the true
/// visit counts, full scale = min_visits) and `quad_<i>/trail` (nav_msgs/Path of robot i's walk).
/// Also subscribes `quad_<i>/dropped_updates` (std_msgs/UInt32, the quad nodes' message-loss fault): when any
/// robot published one, the report gets "dropped_updates", one count per robot (-1: none received from it).
///
/// The true counts come from the updates (CoverageTracker): robot i's path is its start, then the `to` of each
/// of its updates. The run is over when every free cell has >= min_visits visits AND every robot's pose has
/// reached its path's last vertex (so sim_time_s is the physical coverage time), or ~arrival_timeout after the
/// counts became complete: a robot that has not arrived then (e.g. its node died) did not make its last move,
/// which is dropped from its path and listed in "not_arrived" ("ended_by": "arrival_timeout"), so the verdict
/// stays true to the paths. Then the monitor writes the
/// result JSON (interfaces.md; lower_bound = onlineLowerBound, "sim": {kind, sim_time_s, wall_time_s,
/// real_time_factor, collisions: 0}, "ended_by": "coverage") atomically to ~report and shuts down (exit 0): with
/// required="true" in the launch file this ends the whole run. After ~timeout it writes the report anyway
/// ("ended_by": "timeout"). The exit code is kExitTimeout whenever the report's coverage is incomplete.
///
/// Startup gate and end of the run (issue 11, run_lifecycle.h): the monitor is the online run's gatekeeper. It
/// publishes `run_state` (latched) WAITING, subscribes every `quad_<i>/heartbeat` and publishes STARTED when every
/// robot has sent its first heartbeat (the robot is connected and has its first pose); sim_clock and bullet_sim hold
/// /clock until then, and ~timeout, sim_time_s and wall_time_s count from then. If not every robot is ready within
/// ~startup_timeout wall seconds, the run ends at once: "ended_by": "startup_timeout", the report's "not_ready" lists
/// the robots that never announced themselves ready (always present, empty otherwise; "never_heard": those whose node
/// never sent a heartbeat at all), coverage incomplete, exit kExitTimeout. Whatever
/// ends the run, the monitor publishes ENDED on `run_state` after writing the report (every node of the run exits on
/// it) and shuts down 0.5 s (wall) later, so the message is delivered.
///
/// Mission commands (issue 14): the service `mission_command` (srv/MissionCommand.srv) takes the ground
/// station's commands and relays them to the quads on `quadCtrlSignal`: start, hold, resume, return and land to
/// every robot (START, HOLD, RESUME, RETURN, LAND); replan_without N sends STOP to robot N, which hovers for good,
/// and the others go on covering (online algorithms need no plan): N's arrival is no longer awaited and the report
/// lists it in "left_out". After return (land) the run ends once every robot is within ~arrival_tolerance of
/// its start (below 0.3 m height), or ~arrival_timeout after the command, with "ended_by": "return" ("land")
/// and the paths as flown until the command (the quads finish their current move first).
class CoverageMonitorNode {
 public:
  /// @throw ParameterError for a bad parameter, map or start.
  explicit CoverageMonitorNode(ros::NodeHandle private_node) : CoverageMonitorNode(ros::NodeHandle(), private_node) {}
  /// `node` is the handle of the node's topics, timers and services (a nodelet's getNodeHandle(); the one-arg
  /// form uses the root namespace of the process); the parameters are read from `private_node`.
  CoverageMonitorNode(ros::NodeHandle node, ros::NodeHandle private_node);
  int exitCode() const { return exit_code_; }

 private:
  void onUpdate(const CountUpdateStamped& message);
  void onPose(int robot, const geometry_msgs::PoseStamped& pose);
  /// onPose for every entry (an id out of range is skipped).
  void onSwarmPoses(const SwarmPoses& poses);
  void onTimer(const ros::TimerEvent& event);
  /// Field runs (issue 12): a vehicle the field bridge reports out of the plan (lost, failed) is not waited for.
  void onVehicleState(int robot, const FieldVehicleState& state);
  void publishState();
  /// True when robot's pose is within ~arrival_tolerance of its path's last vertex (or it never moved).
  bool arrived(int robot) const;
  bool allArrived() const;
  void checkDone();
  void finish(bool timed_out);
  /// The startup gate opened (the run starts) or timed out (the run ends).
  void onGate(StartupGate::State state);
  /// Sim seconds since the first valid ROS time seen (0 before).
  double elapsed();
  /// The `mission_command` service (issue 14): relays the command on quadCtrlSignal.
  bool onMissionCommand(MissionCommand::Request& request, MissionCommand::Response& response);
  /// After return / land: true when every robot is home (landed).
  bool missionAbortDone() const;

  CoverageMonitorParams params_;
  CoverageProblem problem_;
  std::unique_ptr<CoverageTracker> tracker_;
  std::vector<bool> has_pose_;
  std::vector<geometry_msgs::PoseStamped> poses_;
  std::vector<TrajectoryLength> flown_;  ///< metres flown per robot, from every pose (robots[i].distance_m)
  ros::Time start_time_;
  double counts_complete_at_ = -1.0;  ///< elapsed() when the counts became complete; -1 before
  ros::WallTime wall_start_;
  bool dirty_ = true;
  bool done_ = false;
  int exit_code_ = 0;
  std::vector<bool> left_out_;  ///< robots dropped by replan_without (their arrival is not awaited)
  std::string abort_command_;   ///< "return" or "land" once commanded; empty before
  double abort_at_ = -1.0;      ///< elapsed() at that command

  ros::NodeHandle node_;
  ros::Subscriber update_sub_;
  std::vector<ros::Subscriber> pose_subs_;
  std::vector<ros::Subscriber> vehicle_state_subs_;  ///< quad_<i>/state (field runs)
  std::vector<bool> lost_;                           ///< robot i's vehicle was reported lost
  std::vector<ros::Subscriber> dropped_subs_;        ///< quad_<i>/dropped_updates
  std::vector<int> dropped_updates_;                 ///< their last counts; -1 before the first
  ros::Publisher coverage_pub_;
  ros::Publisher count_map_pub_;
  std::vector<ros::Publisher> trail_pubs_;
  ros::Timer timer_;
  ros::ServiceServer command_service_;
  ros::Publisher ctrl_pub_;
  std::unique_ptr<RunGatekeeper> gatekeeper_;
  bool run_started_ = false;
  bool startup_timed_out_ = false;
  ros::WallTimer shutdown_timer_;
};

}  // namespace swarm_coverage
