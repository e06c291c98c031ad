#include "swarm_coverage/ros/offline_quad_node.h"

#include <cmath>

#include "swarm_coverage/core/bfs_distances.h"
#include "swarm_coverage/ros/conversions.h"
#include "swarm_coverage/ros/intra_process.h"
#include "swarm_coverage/ros/offline_network.h"
#include "swarm_coverage/ros/topic_names.h"

namespace swarm_coverage {

OfflineQuadParams OfflineQuadParams::read(const ParameterReader& params, const std::vector<std::string>& positional) {
  if (positional.size() > 3)
    throw ParameterError("too many positional arguments (" + std::to_string(positional.size()) +
                         "); thesis Table 7.1 (offline robot controller): ROBOT_ID Z CONTROL_MODE");
  OfflineQuadParams p;
  const auto given = [&](std::size_t i) { return positional.size() > i; };
  p.robot_id = given(0) ? parsePositionalInt("1 (robot id)", positional[0]) : params.requiredInt("robot_id");
  p.z = given(1) ? parsePositionalDouble("2 (flight height z)", positional[1]) : params.optionalDouble("z", p.z);
  p.control_mode = parseControlMode(given(2) ? positional[2] : params.optionalString("control_mode", "sim"));
  p.map_file = params.requiredString("map");
  p.frame_id = params.optionalString("frame_id", p.frame_id);
  p.planner.crit_dist = params.optionalDouble("crit_dist", p.planner.crit_dist);
  p.planner.reach_threshold = params.optionalDouble("reach_threshold", p.planner.reach_threshold);
  p.settle_speed = params.optionalDouble("settle_speed", p.settle_speed);
  p.heartbeat_period = params.optionalDouble("heartbeat_period", p.heartbeat_period);
  p.planner.mode = p.control_mode;
  if (p.robot_id < 0) throw ParameterError("robot id must be non-negative, not " + std::to_string(p.robot_id));
  if (!std::isfinite(p.z)) throw ParameterError("flight height z must be a finite number");
  requirePositive(p.settle_speed, "settle_speed", "[m/s]");
  requirePositive(p.heartbeat_period, "heartbeat_period", "[s]");
  return p;
}

OfflineQuadNode::OfflineQuadNode(ros::NodeHandle node, ros::NodeHandle private_node,
                                 const std::vector<std::string>& positional)
    : OfflineQuadNode(std::move(node), std::move(private_node), positional, PoseFeed::kOwnTopics) {}

OfflineQuadNode::OfflineQuadNode(ros::NodeHandle node, ros::NodeHandle private_node,
                                 const std::vector<std::string>& positional, PoseFeed feed)
    : params_(OfflineQuadParams::read(ParameterReader(private_node), positional)),
      graph_(loadMapParameter(params_.map_file)),
      node_(std::move(node)) {
  try {
    planner_ = std::make_unique<WaypointPlanner>(graph_.map(), params_.z, params_.planner);
  } catch (const std::invalid_argument& e) {
    throw ParameterError(e.what());
  }
  const int queue = 100;
  target_pub_ = node_.advertise<geometry_msgs::PoseStamped>(targetTopic(params_.robot_id), 10);
  completed_pub_ = node_.advertise<PathCompleted>(kPathCompletedTopic, queue);
  command_sub_ =
      node_.subscribe(kCtrlSignalTopic, queue, &OfflineQuadNode::onCommand, this, ros::TransportHints().tcpNoDelay());
  noteSubscriber(node_, kCtrlSignalTopic);
  if (feed == PoseFeed::kOwnTopics) {
    pose_sub_ = node_.subscribe(poseTopic(params_.robot_id), 10, &OfflineQuadNode::onPose, this,
                                ros::TransportHints().tcpNoDelay());
    noteSubscriber(node_, poseTopic(params_.robot_id));
  }
  lifecycle_ = std::make_unique<RunLifecycle>(node_, "quadOffline " + std::to_string(params_.robot_id));
  heartbeat_ = std::make_unique<RobotHeartbeat>(
      node_, params_.robot_id, params_.heartbeat_period,
      [this] { return has_pose_ && target_pub_.getNumSubscribers() > 0; },
      [this] { return command_sub_.getNumPublishers() > 0 && completed_pub_.getNumSubscribers() > 0; },
      [this] { return plan_id_; });
  ROS_INFO("quadOffline %d on %s: z %.2f m, %s mode; waiting for START", params_.robot_id, params_.map_file.c_str(),
           params_.z, params_.control_mode == ControlMode::kSim ? "sim" : "field");
}

void OfflineQuadNode::report(std::uint32_t plan_id, std::uint8_t status) {
  completed_pub_.publish(makePathCompleted(params_.robot_id, plan_id, status, ros::Time::now()));
}

void OfflineQuadNode::onCommand(const QuadCtrlSignal& signal) {
  if (signal.robot != params_.robot_id && signal.robot != QuadCtrlSignal::ALL_ROBOTS) return;
  if (signal.command == QuadCtrlSignal::STOP) {
    if (flying_) {
      report(plan_id_, PathCompleted::ABORTED);
      ROS_INFO("quadOffline %d: STOP during plan %u; hovering", params_.robot_id, plan_id_);
    }
    flying_ = false;
    if (commanded_) hold_request_ = true;
    return;
  }
  if (signal.command == QuadCtrlSignal::HOLD || signal.command == QuadCtrlSignal::RESUME ||
      signal.command == QuadCtrlSignal::RETURN || signal.command == QuadCtrlSignal::LAND) {
    onMissionCommand(signal);
    return;
  }
  if (returning_ || landing_) return;  // the mission was given up
  if (signal.command != QuadCtrlSignal::START && signal.command != QuadCtrlSignal::REPLAN) {
    ROS_WARN_THROTTLE(5.0, "quadOffline %d: ignoring unknown command %u", params_.robot_id, signal.command);
    return;
  }
  if (signal.plan_id < plan_id_) return;  // stale
  if (signal.plan_id == plan_id_) {       // a repeat: kernelNode has not heard our report yet
    if (completed_) report(plan_id_, PathCompleted::COMPLETED);
    return;
  }
  const Path path(signal.path.begin(), signal.path.end());
  const std::string defect = describeWalkDefect(graph_, path);
  if (flying_) report(plan_id_, PathCompleted::ABORTED);
  plan_id_ = signal.plan_id;
  commanded_ = true;
  if (!defect.empty()) {
    ROS_ERROR("quadOffline %d: refusing plan %u: %s", params_.robot_id, plan_id_, defect.c_str());
    flying_ = false;
    completed_ = false;
    hold_request_ = true;
    report(plan_id_, PathCompleted::FAILED);
    return;
  }
  path_ = path;
  if (home_ < 0) home_ = path_.front();
  index_ = 0;
  flying_ = true;
  completed_ = false;
  new_target_ = true;
  hold_request_ = false;
  ROS_INFO("quadOffline %d: %s plan %u, %zu vertices from %d", params_.robot_id, commandName(signal.command), plan_id_,
           path_.size(), path_.front());
  heartbeat_->beatNow();  // kernelNode stops repeating the command once a heartbeat names its plan
}

void OfflineQuadNode::approachPlanStart(const Eigen::Vector3d& position) {
  const VertexId here = graph_.map().cellAt(position.x(), position.y());
  if (here < 0 || here == path_.front() || !graph_.isVertex(here)) return;
  const Path approach = bfsTree(graph_, here).pathTo(path_.front());
  if (approach.empty()) return;  // another component: fly straight, as commanded
  path_.insert(path_.begin(), approach.begin(), approach.end() - 1);
  ROS_INFO("quadOffline %d: plan %u starts at %d but the vehicle is over %d; reaching it through %zu street cells",
           params_.robot_id, plan_id_, approach.back(), here, approach.size() - 1);
}

void OfflineQuadNode::estimateSpeed(const Eigen::Vector3d& position, const ros::Time& stamp) {
  if (have_last_pose_ && stamp > last_stamp_)
    speed_ = (position - last_position_).norm() / (stamp - last_stamp_).toSec();
  have_last_pose_ = true;
  last_position_ = position;
  last_stamp_ = stamp;
}

void OfflineQuadNode::onPose(const geometry_msgs::PoseStamped& pose) {
  geometry_msgs::PoseStamped target;
  if (answerPose(pose, &target)) publishShared(target_pub_, std::move(target));
}

bool OfflineQuadNode::answerPose(const geometry_msgs::PoseStamped& pose, geometry_msgs::PoseStamped* answer) {
  const Eigen::Vector3d position = positionOf(pose);
  has_pose_ = true;
  estimateSpeed(position, pose.header.stamp);
  if (!commanded_) return false;  // on the ground until the first command (thesis ch. 4)
  if (hold_request_) {
    planner_->setTarget(position, position);
    hold_request_ = false;
  }
  if (new_target_) {
    approachPlanStart(position);
    planner_->setTargetVertex(path_[index_], position);
    new_target_ = false;
  }
  if (flying_ && planner_->update(position)) {
    if (obeyMissionCommand(position)) {
      // held, or landing: no next vertex
    } else if (index_ == 0 && speed_ > params_.settle_speed) {
      // a new plan: brake at its first vertex before turning, so leftover speed cannot swing the vehicle sideways
    } else if (index_ + 1 < path_.size()) {
      ++index_;
      planner_->setTargetVertex(path_[index_], position);
    } else if (returning_) {
      flying_ = false;
      ROS_INFO("quadOffline %d: home at %d", params_.robot_id, path_.back());
    } else {
      flying_ = false;
      completed_ = true;
      report(plan_id_, PathCompleted::COMPLETED);
      ROS_INFO("quadOffline %d: plan %u completed at %d", params_.robot_id, plan_id_, path_.back());
    }
  } else if (!flying_) {
    planner_->update(position);
  }
  Eigen::Vector3d target = planner_->command();
  if (landing_ && !flying_) target.z() = 0.0;
  *answer = toPoseStamped(target, params_.frame_id, ros::Time::now());
  return true;
}

void OfflineQuadNode::onMissionCommand(const QuadCtrlSignal& signal) {
  ROS_INFO("quadOffline %d: %s", params_.robot_id, commandName(signal.command));
  if (signal.command == QuadCtrlSignal::HOLD) {
    held_ = true;
  } else if (signal.command == QuadCtrlSignal::RESUME) {
    held_ = false;
  } else if (!returning_ && !landing_) {  // RETURN or LAND: the plan is given up
    if (flying_) report(plan_id_, PathCompleted::ABORTED);
    completed_ = false;
    returning_ = signal.command == QuadCtrlSignal::RETURN;
    landing_ = signal.command == QuadCtrlSignal::LAND;
    held_ = false;
    if (!commanded_) return;  // still on the ground
    if (!flying_) {           // hovering: act from here at the next pose
      path_ = {planner_->targetVertex() >= 0 ? planner_->targetVertex() : home_};
      index_ = 0;
      flying_ = true;
      new_target_ = true;
    }
  }
}

bool OfflineQuadNode::obeyMissionCommand(const Eigen::Vector3d& position) {
  if (landing_) {
    flying_ = false;  // descend here (onPose sends z = 0)
    return true;
  }
  if (returning_ && !heading_home_ && home_ >= 0) {  // the first vertex reached after RETURN: head home
    const Path home = bfsTree(graph_, path_[index_]).pathTo(home_);
    heading_home_ = true;
    if (home.size() >= 2) {
      path_ = home;
      index_ = 1;
      planner_->setTargetVertex(path_[index_], position);
      return true;
    }
    path_ = {path_[index_]};
    index_ = 0;
    return false;  // already home: the end of the way home
  }
  return held_;
}

}  // namespace swarm_coverage
