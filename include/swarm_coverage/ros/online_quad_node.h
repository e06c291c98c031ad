/// @file online_quad_node.h
/// One robot of the online coverage network (thesis ch. 3, Fig. 3.1; executables quadNodeCount, quadLRTA,
/// quadEdgeCount, quadPatrolGRAPH of ch. 7): a thin ROS layer over CoverageAgent and WaypointPlanner.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>

#include <memory>
#include <string>
#include <vector>

#include "swarm_coverage/CountUpdateStamped.h"
#include "swarm_coverage/online/coverage_agent.h"
#include "swarm_coverage/QuadCtrlSignal.h"
#include "swarm_coverage/core/seeded_random.h"
#include "swarm_coverage/online/online_algorithm.h"
#include "swarm_coverage/ros/intra_process.h"
#include "swarm_coverage/ros/node_params.h"
#include "swarm_coverage/ros/update_latency_log.h"
#include "swarm_coverage/ros/run_lifecycle.h"
#include "swarm_coverage/sim/waypoint_planner.h"

namespace swarm_coverage {

/// The parameters of an online quad node, read once.
///
/// Private parameters: ~robot_id, ~robots (both required), ~map (required), ~z [m] (flight height, default 1.0),
/// ~control_mode (sim|field, default sim), ~starts (every robot's start, comma list; see resolveStarts),
/// ~start (this robot's start; default starts[robot_id]; must agree with ~starts when both are given),
/// ~min_visits (default 1), ~seed (run seed, default 0; the robot's tie-breaking stream is robotSeed(seed, id)),
/// ~frame_id (default "map"), ~allow_unreachable (default false), ~wait_for_monitor (default true: the first
/// decision waits until the coverage monitor listens too), ~wait_for_run (default true: the first decision also waits
/// for the monitor's STARTED on run_state, issue 11), ~heartbeat_period [s of ROS time] (1.0: quad_<i>/heartbeat,
/// RobotHeartbeat), ~crit_dist, ~reach_threshold [m] (WaypointPlannerParams).
/// quadPatrolGRAPH only: ~uniform_p (default false: run the offline phase, thesis 3.4.1, optimizeTransitionMatrix
/// through its cache), ~epsilon (the offline phase's floor, default 0.1), ~offline_cache (cache folder, default
/// defaultOfflinePhaseCacheDir(); "" = no cache).
/// ~drop_probability (default 0; issue 13's message-loss fault): each update of another robot received on
/// updateLRTACount is dropped with this probability, never this robot's own echo; seeded by ~seed and robot_id.
/// ~latency_log (default off): a CSV of this node's wall publish and receive times on updateLRTACount
/// (UpdateLatencyLog, issue 11); when not given and the global /latency_log_dir is set (online.launch
/// latency_log_dir:=DIR), DIR/quad_<robot_id>_updates.csv.
/// The thesis's positional arguments (Table 7.1) override the same parameters when given:
/// `ROBOT_ID MAP Z CONTROL_MODE START_VERTEX MIN_VISITS` (any leading part of that list).
struct OnlineQuadParams {
  int robot_id = 0;
  int robots = 1;
  std::string map_file;
  double z = 1.0;
  ControlMode control_mode = ControlMode::kSim;
  std::string starts_text;
  int start = -1;  ///< -1: starts[robot_id]
  int min_visits = 1;
  int seed = 0;
  std::string frame_id = "map";
  bool allow_unreachable = false;
  bool wait_for_monitor = true;
  bool wait_for_run = true;
  double heartbeat_period = 1.0;
  /// ~start_held: begin held (hover at the start) until the monitor relays START or RESUME (issue 14).
  bool start_held = false;
  WaypointPlannerParams planner;
  bool uniform_p = false;
  double epsilon = 0.1;
  std::string offline_cache;
  double drop_probability = 0.0;  ///< in [0, 1]
  std::string latency_log;  ///< "" = no latency log

  /// Reads and checks the parameters (not yet against the map).
  /// @throw ParameterError for a missing or malformed one.
  static OnlineQuadParams read(const ParameterReader& params, const std::vector<std::string>& positional);
};

/// Robot `robot_id` of the online network.
///
/// Topics: subscribes `quad_<i>/pose` (geometry_msgs/PoseStamped) and the global `updateLRTACount`
/// (CountUpdateStamped); publishes `quad_<i>/target` (PoseStamped, WaypointPlanner::command(), once per pose
/// received) and its own decisions on `updateLRTACount`.
///
/// Behaviour (thesis Algorithm 1): it first flies to its start vertex at height z (take-off). Each time the
/// current target vertex is reached it checks U (CoverageAgent::believesCoverageComplete(min_visits)): if
/// empty it hovers there for good; otherwise it chooses the next vertex, publishes the update and heads for it.
/// Every received update goes through CoverageAgent::receive (its own echo is a duplicate).
///
/// No message lost at start or end: the first decision waits until `updateLRTACount` has every robot (and the
/// monitor, ~wait_for_monitor) as subscriber; TCPROS then delivers every update in order. The node never exits
/// by itself (the thesis code published and shut down in the same tick): it hovers, and the coverage monitor
/// ends the run.
///
/// Run life (issue 11, run_lifecycle.h): once its first pose has arrived and its target has a subscriber (the
/// vehicle) it heartbeats on `quad_<i>/heartbeat` every ~heartbeat_period; it is ready (heartbeat `ready`, the
/// monitor's startup gate) when every expected subscriber listens on `updateLRTACount`. Its first
/// decision waits for the monitor's STARTED (~wait_for_run). It exits when the run ends (ENDED on `run_state`) or the
/// master is gone.
///
/// Mission commands (issue 14): it also subscribes `quadCtrlSignal` (QuadCtrlSignal, from the coverage monitor,
/// which relays the ground station). Each takes effect once the current move is finished (the count update of
/// that move is already out): HOLD hovers there (no decision) until RESUME or START; STOP (to this robot: left
/// out of the mission) hovers there for good; RETURN flies the shortest street path back to the start vertex
/// and hovers; LAND descends to z = 0 at that vertex. No count update is published after STOP, RETURN or LAND.
///
/// Message loss (~drop_probability > 0): the updates it drops are counted on `quad_<i>/dropped_updates`
/// (std_msgs/UInt32, latched, 0 at start), which the coverage monitor writes into its report.
class OnlineQuadNode {
 public:
  /// @param algorithm "nc", "lrta", "ec" or "pg" (fixed per executable)
  /// @throw ParameterError for missing/bad parameters: bad map (MapFormatError text), robot id out of range,
  /// start on an obstacle or outside the map, unreachable cells, bad control mode.
  OnlineQuadNode(ros::NodeHandle private_node, const std::string& algorithm, const std::vector<std::string>& positional)
      : OnlineQuadNode(ros::NodeHandle(), private_node, algorithm, positional) {}
  /// `node` is the handle of the node's topics, timers and services (a nodelet's getNodeHandle(); the one-arg
  /// form uses the root namespace of the process); the parameters are read from `private_node`.
  OnlineQuadNode(ros::NodeHandle node, ros::NodeHandle private_node, const std::string& algorithm,
                 const std::vector<std::string>& positional);
  /// `feed`: where the poses come from and the targets go (intra_process.h).
  OnlineQuadNode(ros::NodeHandle node, ros::NodeHandle private_node, const std::string& algorithm,
                 const std::vector<std::string>& positional, PoseFeed feed);

  /// One pose of this robot's vehicle: updates the planner and decides as a pose on quad_<i>/pose does, and
  /// sets `target` to the robot's answer (what it publishes on quad_<i>/target with PoseFeed::kOwnTopics).
  /// Returns true (an online robot answers every pose).
  bool answerPose(const geometry_msgs::PoseStamped& pose, geometry_msgs::PoseStamped* target);

  /// 0: the node only ends by ros::shutdown().
  int exitCode() const { return 0; }

  const OnlineQuadParams& params() const { return params_; }

 private:
  void onPose(const geometry_msgs::PoseStamped& pose);
  /// Drops another robot's update with ~drop_probability (counted), else hands it to the agent.
  void onUpdate(const CountUpdateStamped& message);
  void publishDroppedCount();
  /// Mission commands relayed by the monitor on quadCtrlSignal (issue 14).
  void onCtrlSignal(const QuadCtrlSignal& signal);
  /// At a reached vertex while a mission command holds the robot: the next return hop, or nothing.
  void obeyCommandAt(VertexId current, const Eigen::Vector3d& position);
  /// The target to publish: the planner's command, or the reached vertex at z = 0 once landing.
  Eigen::Vector3d commandedTarget() const;
  /// True once every expected subscriber has listened on updateLRTACount (then for good: a robot that dies later
  /// must not stop the others).
  bool networkReady();
  /// Called at a reached vertex: Algorithm 1's loop body.
  void decideAt(VertexId current, const Eigen::Vector3d& position);

  OnlineQuadParams params_;
  CoverageProblem problem_;
  std::unique_ptr<OnlineCoverageAlgorithm> algorithm_;
  std::unique_ptr<CoverageAgent> agent_;
  std::unique_ptr<WaypointPlanner> planner_;
  std::unique_ptr<UpdateLatencyLog> latency_log_;  ///< null unless ~latency_log
  VertexId start_ = -1;
  bool finished_ = false;
  int expected_subscribers_ = 1;
  bool network_ready_ = false;
  bool held_ = false;       ///< HOLD (or ~start_held) until RESUME / START
  bool stopped_ = false;    ///< STOP: left out of the mission, hovers for good
  bool returning_ = false;  ///< RETURN: flies home, then hovers
  bool landing_ = false;    ///< LAND: descends at the reached vertex
  SeededRandom loss_random_;     ///< ~drop_probability's draws
  std::uint32_t dropped_updates_ = 0;  ///< other robots' updates dropped so far
  bool has_pose_ = false;   ///< a pose has arrived (readiness)

  ros::NodeHandle node_;
  ros::Publisher target_pub_;
  ros::Publisher update_pub_;
  ros::Subscriber pose_sub_;
  ros::Subscriber update_sub_;
  ros::Subscriber ctrl_sub_;
  ros::Publisher dropped_pub_;  ///< quad_<i>/dropped_updates, only with ~drop_probability > 0
  std::unique_ptr<RunLifecycle> lifecycle_;
  std::unique_ptr<RobotHeartbeat> heartbeat_;
};

/// The main() of one quad executable: ros::init has run; builds and spins an OnlineQuadNode.
int runOnlineQuadNode(const std::string& algorithm, int argc, char** argv);

}  // namespace swarm_coverage
