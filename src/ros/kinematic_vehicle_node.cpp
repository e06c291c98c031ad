#include "swarm_coverage/ros/kinematic_vehicle_node.h"

#include <cmath>

#include "swarm_coverage/ros/conversions.h"
#include "swarm_coverage/ros/intra_process.h"
#include "swarm_coverage/ros/topic_names.h"

namespace swarm_coverage {

void KinematicMotionParams::readMotion(const ParameterReader& params) {
  map_file = params.requiredString("map");
  starts_text = params.optionalString("starts", "");
  start_z = params.optionalDouble("start_z", start_z);
  speed = params.optionalDouble("speed", speed);
  rate = params.optionalDouble("rate", rate);
  frame_id = params.optionalString("frame_id", frame_id);
  requirePositive(speed, "speed", "[m/s]");
  requirePositive(rate, "rate", "[Hz]");
  if (!std::isfinite(start_z)) throw ParameterError("parameter ~start_z must be finite");
}

KinematicVehicleParams KinematicVehicleParams::read(const ParameterReader& params) {
  KinematicVehicleParams p;
  p.robot_id = params.requiredInt("robot_id");
  if (p.robot_id < 0) throw ParameterError("parameter ~robot_id must be non-negative");
  p.readMotion(params);
  return p;
}

namespace {

Eigen::Vector3d startPosition(const KinematicVehicleParams& p) {
  const NavigationGraph graph(loadMapParameter(p.map_file));
  const std::vector<VertexId> listed = parseVertexList("starts", p.starts_text);
  // One listed start (or none) serves every robot, as for the quad nodes.
  const int robots = listed.size() > 1 ? static_cast<int>(listed.size()) : p.robot_id + 1;
  if (p.robot_id >= robots)
    throw ParameterError("robot id " + std::to_string(p.robot_id) + " is out of range: ~starts lists " +
                         std::to_string(listed.size()) + " starts");
  const VertexId start = resolveStarts(graph, p.starts_text, robots)[static_cast<std::size_t>(p.robot_id)];
  return Eigen::Vector3d(graph.map().cellCenterX(start), graph.map().cellCenterY(start), p.start_z);
}

}  // namespace

KinematicVehicleNode::KinematicVehicleNode(ros::NodeHandle node, ros::NodeHandle private_node)
    : params_(KinematicVehicleParams::read(ParameterReader(private_node))),
      vehicle_(startPosition(params_), params_.speed),
      node_(std::move(node)) {
  const bool latch = true;  // the first pose stays available to a robot that subscribes late
  pose_pub_ = node_.advertise<geometry_msgs::PoseStamped>(poseTopic(params_.robot_id), 10, latch);
  target_sub_ = node_.subscribe(targetTopic(params_.robot_id), 10, &KinematicVehicleNode::onTarget, this,
                                ros::TransportHints().tcpNoDelay());
  publishShared(pose_pub_, toPoseStamped(vehicle_.position(), params_.frame_id, ros::Time::now()));
  timer_ = node_.createTimer(ros::Duration(1.0 / params_.rate), &KinematicVehicleNode::onTimer, this);
  lifecycle_ = std::make_unique<RunLifecycle>(node_, "vehicle " + std::to_string(params_.robot_id));
}

void KinematicVehicleNode::onTarget(const geometry_msgs::PoseStamped& target) {
  vehicle_.setTarget(positionOf(target));
}

void KinematicVehicleNode::onTimer(const ros::TimerEvent& event) {
  const ros::Time now = event.current_real;
  if (!last_update_.isZero()) vehicle_.update((now - last_update_).toSec());
  last_update_ = now;
  publishShared(pose_pub_, toPoseStamped(vehicle_.position(), params_.frame_id, now));
}

}  // namespace swarm_coverage
