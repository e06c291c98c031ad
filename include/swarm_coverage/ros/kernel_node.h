/// @file kernel_node.h
/// kernelNode, the central node of the offline network (thesis ch. 4, Fig. 4.1): plans closed coverage walks
/// (include/swarm_coverage/offline/coverage_planner.h), commands the quadOffline robots over `quadCtrlSignal`,
/// waits for their `pathCompleted`, handles robot failures by replanning, writes the result JSON and ends the run.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarm_coverage/FieldVehicleState.h"
#include "swarm_coverage/MissionCommand.h"
#include "swarm_coverage/PathCompleted.h"
#include "swarm_coverage/core/failure_detector.h"
#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/offline/coverage_planner.h"
#include "swarm_coverage/offline/replan_mission.h"
#include "swarm_coverage/ros/node_params.h"
#include "swarm_coverage/ros/run_lifecycle.h"

namespace swarm_coverage {

/// Exit code of a kernelNode whose run ended without complete coverage (~run_timeout, or no robot left).
constexpr int kKernelExitIncomplete = 3;
/// Exit code when the report cannot be written.
constexpr int kKernelExitReportFailed = 1;

/// The parameters of kernelNode, read once.
///
/// Private parameters: ~map, ~robots, ~report (the result JSON path) required; ~starts (comma list, one per
/// robot or one for all; default every robot at the first free cell, interfaces.md), ~algorithm (a `coverage
/// plan --algorithm` name; default defaultAlgorithm(|V|)), ~time_limit [s wall] (planner budget, default
/// PlannerOptions' 5), ~seed (planner seed, default 1), ~min_visits (accepted for launch-file symmetry; offline
/// plans visit every vertex at least once, so a value > 1 only draws a warning and the report states
/// min_visits 1 with "requested_min_visits"), ~timeout [s of ROS time] (a robot whose newest heartbeat on
/// quad_<i>/heartbeat was sent this long ago, and from which nothing came for ~min_wall_silence wall seconds of
/// listening (default 1), is declared failed, default 5; FailureDetector, core/failure_detector.h: it must exceed
/// sim_clock's ~max_lead plus the robots' ~heartbeat_period), ~startup_timeout [s wall] (how long the startup gate
/// waits for every robot's first heartbeat, default 120; then the run ends, "ended_by": "startup_timeout"),
/// ~run_timeout [s of ROS time] (end with an incomplete report, default 600; 0 = none), ~resend_period [s of ROS time]
/// (commands are repeated until answered, default 1), ~arrival_tolerance [m] (x/y distance at which a pose reaches a
/// vertex, default 0.3), ~shutdown_delay [s wall] (between the final STOP and the shutdown, so it is delivered, default
/// 0.5), ~sim_kind (written as "sim"."kind", default "kinematic"), ~frame_id ("map"), ~allow_unreachable (false),
/// ~sim_service (empty; else the simulator's FinishSim service, e.g. bullet_sim's "finish_sim": at the end kernelNode
/// stops the simulator through it and writes its "sim" figures and "images", see sim_report.h). The thesis's positional
/// arguments (Table 7.1, offline kernelNode) override the same parameters when given: `MAP ROBOTS`. ~wait_for_start
/// (false; issue 14): plan, then send START only after the ground station's start (see KernelNode, "Mission commands").
struct KernelParams {
  std::string map_file;
  int robots = 1;
  std::string report_file;
  std::string starts_text;
  std::string algorithm;  ///< empty: defaultAlgorithm
  PlannerOptions planner;
  int min_visits = 1;
  double timeout = 5.0;
  double min_wall_silence = 1.0;
  double startup_timeout = 120.0;
  double run_timeout = 600.0;
  double resend_period = 1.0;
  double arrival_tolerance = 0.3;
  double shutdown_delay = 0.5;
  /// ~wait_for_start (false): plan, then wait for the ground station's start (mission_command) before START.
  bool wait_for_start = false;
  std::string sim_kind = "kinematic";
  std::string frame_id = "map";
  bool allow_unreachable = false;
  std::string sim_service;

  /// @throw ParameterError for a missing or malformed parameter.
  static KernelParams read(const ParameterReader& params, const std::vector<std::string>& positional);
};

/// The offline central node.
///
/// Topics: publishes `quadCtrlSignal` (QuadCtrlSignal), `coverage` (std_msgs/Float32, latched: the fraction of
/// free cells on the flown paths) and `quad_<i>/trail` (nav_msgs/Path, latched); subscribes `pathCompleted`,
/// `quad_<i>/pose` (progress) and `quad_<i>/target` (heartbeat). Protocol: offline_network.h.
///
/// Run: the constructor plans (planCoverage; plan_id 1). kernelNode is the offline run's gatekeeper (issue 11,
/// run_lifecycle.h): it publishes `run_state` WAITING and waits for every robot's first heartbeat on
/// `quad_<i>/heartbeat` (sent once the robot hears kernelNode and has its vehicle's first pose); then it publishes
/// STARTED (the clock starts) and each robot gets START with its closed walk, repeated every ~resend_period until
/// its heartbeat names that plan_id (then every 10 ~resend_period, until it reports COMPLETED for it: the plans
/// are the biggest messages of the run and every robot receives every one); ~run_timeout and the failure detection
/// count from then. A robot not ready within ~startup_timeout ends the run at once ("ended_by": "startup_timeout",
/// coverage incomplete, its id in the report's "not_ready", which is always present; "never_heard" lists those whose
/// node never sent a heartbeat). A robot is done when it has reported COMPLETED and its pose has reached the end of its
/// path (or ~resend_period after the report, whichever comes first).
///
/// Failures (the thesis code never handled them): a robot not done that the FailureDetector finds silent (its
/// own heartbeat stamps, not the delivery of other topics), or that reports FAILED, is declared failed, sent STOP,
/// and listed in the report's "failures" ({"robot", "time_s" (ROS time since the first START), "reason"}).
/// The free vertices on no flown path are then replanned among the surviving robots from the last vertex each
/// has reached (replanWalks: walks that end at each robot's start), sent as REPLAN with a new plan_id (one
/// counter for the run). When every surviving robot is done and some vertex is still on no flown path (a pose
/// that was missed), the same replan runs again (at most ~robots + 5 replans in all). The bookkeeping (plans,
/// progress, completions, failures, replans) is the ROS-free ReplanningMission; this node adds the timing and
/// the messages.
///
/// End: the result JSON (makeCoverageReport; paths = the vertices each robot was seen to reach on its pose
/// topic, so a failed robot's path ends where it failed; lower_bound = closedWalkLowerBound of the plan;
/// extras "sim", "ended_by" (coverage | timeout | startup_timeout | no-robots-left | replan-limit), "failures",
/// "replans", "plan" (the first plan's max/total length), "paths_from": "pose", "not_ready", "missed_heartbeats" (sum
/// of the sequence gaps seen)) is written atomically to ~report, STOP goes to ALL_ROBOTS and ENDED to `run_state`
/// (every node of the run exits on it), and after ~shutdown_delay the node shuts down: exit 0 on complete coverage,
/// kKernelExitIncomplete otherwise, kKernelExitReportFailed if the report cannot be written. With required="true" this
/// ends the launch.
///
/// Mission commands (issue 14): the service `mission_command` (srv/MissionCommand.srv) takes the ground
/// station's commands. start: sends START when ~wait_for_start held it back (else refused: already started);
/// hold, resume, return, land: broadcast as HOLD, RESUME, RETURN, LAND on quadCtrlSignal; replan_without N:
/// robot N is declared failed ("left out by the ground station"), sent STOP, and the unvisited cells are
/// replanned among the others exactly as for a silent robot; the answer carries the new plan id. After return
/// (land) no command is repeated and no robot is declared failed; the run ends ("ended_by": "return" / "land")
/// once every robot is within ~arrival_tolerance of its start (below 0.3 m height), or kAbortGrace s after.
class KernelNode {
 public:
  /// @throw ParameterError for bad parameters, map or starts, an unknown algorithm, a map too large for it, or a
  /// plan that does not cover the map.
  KernelNode(ros::NodeHandle private_node, const std::vector<std::string>& positional)
      : KernelNode(ros::NodeHandle(), private_node, positional) {}
  /// `node` is the handle of the node's topics, timers and services (a nodelet's getNodeHandle(); the one-arg
  /// form uses the root namespace of the process); the parameters are read from `private_node`.
  KernelNode(ros::NodeHandle node, ros::NodeHandle private_node, const std::vector<std::string>& positional);
  int exitCode() const { return exit_code_; }

 private:
  /// The ROS side of one robot (the mission keeps its plan and progress).
  struct RobotLink {
    std::uint32_t plan_in_hand = 0;  ///< the plan_id its newest heartbeat named
    ros::Time last_sent;             ///< zero: send at the next tick
    ros::Time reported_at;           ///< when its COMPLETED for the current plan came
    double z = 0.0;                  ///< last pose height [m] (for the trail; the mission matches x, y to the plan)
    /// last pose [m] (the end of a return / land)
    double x = 0.0, y = 0.0;
    bool has_pose = false;
    TrajectoryLength flown;  ///< metres flown, from every pose (the report's robots[i].distance_m)
  };

  void onCompleted(const PathCompleted& report);
  void onPose(int robot, const geometry_msgs::PoseStamped& pose);
  void onHeartbeat(const Heartbeat& heartbeat);
  /// The startup gate opened (START follows) or timed out (the run ends).
  void onGate(StartupGate::State state);
  /// Field runs (issue 12): a vehicle the field bridge reports out of the plan (lost, failed) is a failed robot.
  void onVehicleState(int robot, const FieldVehicleState& state);
  void onTimer(const ros::WallTimerEvent& event);
  void sendCommand(int robot);
  void fail(int robot, const std::string& reason);
  /// Sends the new plans of `robots` (after a replan) and logs why.
  void sendReplan(const std::vector<int>& robots, const std::string& why);
  void checkDone();
  void finish(const std::string& ended_by);
  void publishState();
  double elapsed() const;
  /// The `mission_command` service (issue 14).
  bool onMissionCommand(MissionCommand::Request& request, MissionCommand::Response& response);
  /// After return / land: true when every robot is home (landed).
  bool missionAbortDone() const;

  KernelParams params_;
  CoverageProblem problem_;
  CoveragePlanResult plan_;
  double plan_runtime_s_ = 0.0;
  std::unique_ptr<ReplanningMission> mission_;
  std::vector<RobotLink> links_;
  bool started_ = false;
  bool done_ = false;
  bool dirty_ = true;
  int exit_code_ = 0;
  ros::Time start_time_;
  ros::WallTime wall_start_;
  ros::WallTime started_wall_;
  bool start_commanded_ = false;  ///< the ground station's start (with ~wait_for_start)
  std::string abort_command_;     ///< "return" / "land" once commanded
  ros::Time abort_at_;

  /// The heartbeats (and the startup gate's poll) have their own queue, which onTimer drains first, on this node's
  /// own thread: behind 50 robots' poses the main queue can lag seconds of wall time (100 s of sim time at 20x),
  /// and a heartbeat waiting there is no silence of its robot (issue 11 item 4: live robots near the end of long
  /// tours were taken for failed in the process layout). Declared before the gatekeeper, which subscribes on it.
  ros::CallbackQueue heartbeat_queue_;
  ros::NodeHandle node_;
  ros::Publisher command_pub_;
  ros::Publisher coverage_pub_;
  std::vector<ros::Publisher> trail_pubs_;
  ros::Subscriber completed_sub_;
  std::vector<ros::Subscriber> pose_subs_;
  std::vector<ros::Subscriber> vehicle_state_subs_;  ///< quad_<i>/state (field runs)
  ros::WallTimer timer_;
  ros::WallTimer shutdown_timer_;
  ros::ServiceServer command_service_;
  std::unique_ptr<FailureDetector> detector_;
  std::unique_ptr<RunGatekeeper> gatekeeper_;
  bool gate_open_ = false;
};

}  // namespace swarm_coverage
