/// @file offline_quad_node.h
/// One robot of the offline network (thesis ch. 4, Fig. 4.1; executable quadOffline of ch. 7): flies the path
/// kernelNode sends, vertex by vertex, with the way-point planner of §2.1.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarm_coverage/PathCompleted.h"
#include "swarm_coverage/QuadCtrlSignal.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/ros/intra_process.h"
#include "swarm_coverage/ros/node_params.h"
#include "swarm_coverage/ros/run_lifecycle.h"
#include "swarm_coverage/sim/waypoint_planner.h"

namespace swarm_coverage {

/// The parameters of quadOffline, read once.
///
/// Private parameters: ~robot_id (required), ~map (required: the cell size and origin that turn the vertex ids
/// of a path into metres; the same map kernelNode plans on), ~z [m] (flight height, default 1.0),
/// ~control_mode (sim|field, default sim), ~frame_id ("map"), ~crit_dist, ~reach_threshold [m]
/// (WaypointPlannerParams), ~settle_speed [m/s] (0.2: a new plan's first vertex counts as reached only once the vehicle
/// is slower than this, see OfflineQuadNode), ~heartbeat_period [s of ROS time] (1.0: quad_<i>/heartbeat, the heartbeat
/// kernelNode's FailureDetector judges, RobotHeartbeat). The thesis's positional arguments (Table 7.1, offline robot
/// controller) override the same parameters when given: `ROBOT_ID Z CONTROL_MODE` (any leading part). The thesis's
/// controller took no map argument; ours needs ~map for the geometry.
struct OfflineQuadParams {
  int robot_id = 0;
  std::string map_file;
  double z = 1.0;
  ControlMode control_mode = ControlMode::kSim;
  std::string frame_id = "map";
  WaypointPlannerParams planner;
  double settle_speed = 0.2;
  double heartbeat_period = 1.0;

  /// @throw ParameterError for a missing or malformed parameter.
  static OfflineQuadParams read(const ParameterReader& params, const std::vector<std::string>& positional);
};

/// Robot `robot_id` of the offline network.
///
/// Topics: subscribes `quadCtrlSignal` (QuadCtrlSignal) and `quad_<i>/pose`; publishes `quad_<i>/target` (once
/// per pose received, while it has a command), `pathCompleted` and `quad_<i>/heartbeat` (Heartbeat, latched: the
/// first one once kernelNode's commands and the vehicle are connected and the first pose arrived, the startup gate's
/// announcement; then one every ~heartbeat_period of ROS time, and of wall time while the clock stands, RobotHeartbeat:
/// what kernelNode's failure detection judges). It
/// exits when the run ends (ENDED on `run_state`) or the master is gone (RunLifecycle).
///
/// Behaviour: it publishes nothing and the vehicle stays on the ground until the first START (or REPLAN) for its
/// id. Then it flies the path: first to path[0] at height z, then to each next vertex once the way-point planner
/// reports the current one reached; at the end it reports COMPLETED and hovers there. A command with a larger
/// plan_id replaces the path (the old one, if unfinished, is reported ABORTED); a repeat of the completed plan
/// is answered with COMPLETED again; older plan_ids are ignored. STOP (to its id or ALL_ROBOTS) hovers where the
/// vehicle is and reports ABORTED if a path was unfinished. A plan whose first vertex is not the cell under the vehicle
/// is reached through the streets first (approachPlanStart; kernelNode's records only count the plan's vertices), and
/// the vehicle brakes there to ~settle_speed before it turns onto the plan: a REPLAN arrives while the vehicle is
/// flying, and turning at speed swings it sideways by more than the 0.16 m a Firefly has on each side in a 1 m street.
/// A path that is not a walk on the map is refused with FAILED. The node never exits by itself (kernelNode ends the
/// run).
///
/// Mission commands relayed by kernelNode from the ground station (issue 14): HOLD hovers at the next vertex
/// reached (targets, the heartbeat, go on) until RESUME; RETURN reports the unfinished plan ABORTED and flies the
/// shortest street path from the next vertex back to its first plan's start; LAND reports ABORTED and descends to
/// z = 0 at the next vertex. After RETURN or LAND, START/REPLAN are ignored.
class OfflineQuadNode {
 public:
  /// @throw ParameterError for missing/bad parameters (bad map, negative robot id, bad control mode or z).
  OfflineQuadNode(ros::NodeHandle private_node, const std::vector<std::string>& positional)
      : OfflineQuadNode(ros::NodeHandle(), private_node, positional) {}
  /// `node` is the handle of the node's topics, timers and services (a nodelet's getNodeHandle(); the one-arg
  /// form uses the root namespace of the process); the parameters are read from `private_node`.
  OfflineQuadNode(ros::NodeHandle node, ros::NodeHandle private_node, const std::vector<std::string>& positional);
  /// `feed`: where the poses come from and the targets go (intra_process.h).
  OfflineQuadNode(ros::NodeHandle node, ros::NodeHandle private_node, const std::vector<std::string>& positional,
                  PoseFeed feed);

  /// One pose of this robot's vehicle, handled as a pose on quad_<i>/pose is. Returns true and sets `target` to
  /// the robot's answer (what it publishes on quad_<i>/target with PoseFeed::kOwnTopics), or false while it has
  /// no command yet (an offline robot is silent until kernelNode's START).
  bool answerPose(const geometry_msgs::PoseStamped& pose, geometry_msgs::PoseStamped* target);

  /// 0: the node only ends by ros::shutdown().
  int exitCode() const { return 0; }

 private:
  void onCommand(const QuadCtrlSignal& signal);
  void onPose(const geometry_msgs::PoseStamped& pose);
  /// HOLD, RESUME, RETURN, LAND (issue 14).
  void onMissionCommand(const QuadCtrlSignal& signal);
  /// At a vertex reached while HOLD / RETURN / LAND applies: true when the path must not advance there.
  bool obeyMissionCommand(const Eigen::Vector3d& position);
  void report(std::uint32_t plan_id, std::uint8_t status);
  /// If the vehicle is over another free cell than the new plan's first vertex (a REPLAN sent while it was between
  /// vertices, or planned from a vertex kernelNode saw it reach a few poses ago), prepends a shortest street path
  /// from that cell, so the vehicle never flies diagonally across buildings to reach the plan.
  void approachPlanStart(const Eigen::Vector3d& position);
  /// Speed [m/s] from the last two poses (their stamps).
  void estimateSpeed(const Eigen::Vector3d& position, const ros::Time& stamp);

  OfflineQuadParams params_;
  NavigationGraph graph_;
  std::unique_ptr<WaypointPlanner> planner_;
  std::uint32_t plan_id_ = 0;  ///< 0: no command yet
  std::vector<VertexId> path_;
  std::size_t index_ = 0;   ///< path_[index_] is the vertex being flown to
  bool commanded_ = false;  ///< a START/REPLAN/STOP was received: targets are published
  bool flying_ = false;     ///< following path_
  bool have_last_pose_ = false;
  Eigen::Vector3d last_position_ = Eigen::Vector3d::Zero();
  ros::Time last_stamp_;
  double speed_ = 0.0;         ///< [m/s], see estimateSpeed
  bool completed_ = false;     ///< path_ flown to its end
  bool new_target_ = false;    ///< aim at path_[index_] at the next pose
  bool hold_request_ = false;  ///< hover where the next pose is (STOP)
  bool held_ = false;          ///< HOLD until RESUME
  bool returning_ = false;     ///< RETURN given
  bool heading_home_ = false;  ///< path_ is the way home
  bool landing_ = false;       ///< LAND
  VertexId home_ = -1;         ///< the first plan's first vertex
  bool has_pose_ = false;      ///< a pose has arrived (readiness)

  ros::NodeHandle node_;
  ros::Publisher target_pub_;
  ros::Publisher completed_pub_;
  ros::Subscriber command_sub_;
  ros::Subscriber pose_sub_;
  std::unique_ptr<RunLifecycle> lifecycle_;
  std::unique_ptr<RobotHeartbeat> heartbeat_;
};

}  // namespace swarm_coverage
