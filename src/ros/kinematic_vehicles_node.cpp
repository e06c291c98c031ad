#include "swarm_coverage/ros/kinematic_vehicles_node.h"

#include <cmath>

#include "swarm_coverage/ros/conversions.h"
#include "swarm_coverage/ros/intra_process.h"
#include "swarm_coverage/ros/topic_names.h"

namespace swarm_coverage {

KinematicVehiclesParams KinematicVehiclesParams::read(const ParameterReader& params) {
  KinematicVehiclesParams p;
  p.robots = params.requiredInt("robots");
  if (p.robots < 1) throw ParameterError("parameter ~robots must be at least 1, not " + std::to_string(p.robots));
  p.readMotion(params);
  return p;
}

namespace {

std::vector<KinematicVehicle> startVehicles(const KinematicVehiclesParams& p) {
  const NavigationGraph graph(loadMapParameter(p.map_file));
  std::vector<KinematicVehicle> vehicles;
  for (const VertexId start : resolveStarts(graph, p.starts_text, p.robots))
    vehicles.emplace_back(Eigen::Vector3d(graph.map().cellCenterX(start), graph.map().cellCenterY(start), p.start_z),
                          p.speed);
  return vehicles;
}

}  // namespace

KinematicVehiclesNode::KinematicVehiclesNode(ros::NodeHandle node, ros::NodeHandle private_node)
    : params_(KinematicVehiclesParams::read(ParameterReader(private_node))),
      vehicles_(startVehicles(params_)),
      node_(std::move(node)) {
  const bool latch = true;  // the first pose stays available to a robot that subscribes late
  for (int i = 0; i < params_.robots; ++i) {
    pose_pubs_.push_back(node_.advertise<geometry_msgs::PoseStamped>(poseTopic(i), 10, latch));
    target_subs_.push_back(node_.subscribe<geometry_msgs::PoseStamped>(
        targetTopic(i), 10,
        [this, i](const geometry_msgs::PoseStamped::ConstPtr& target) {
          vehicles_[static_cast<std::size_t>(i)].setTarget(positionOf(*target));
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
  }
  publishPoses(ros::Time::now());
  timer_ = node_.createTimer(ros::Duration(1.0 / params_.rate), &KinematicVehiclesNode::onTimer, this);
  ROS_INFO("kinematic_vehicles: %d vehicles on %s at %.2f m/s, poses at %.1f Hz", params_.robots,
           params_.map_file.c_str(), params_.speed, params_.rate);
}

void KinematicVehiclesNode::onTimer(const ros::TimerEvent& event) {
  const ros::Time now = event.current_real;
  if (!last_update_.isZero())
    for (KinematicVehicle& vehicle : vehicles_) vehicle.update((now - last_update_).toSec());
  last_update_ = now;
  publishPoses(now);
}

void KinematicVehiclesNode::publishPoses(const ros::Time& stamp) {
  for (std::size_t i = 0; i < vehicles_.size(); ++i)
    publishShared(pose_pubs_[i], toPoseStamped(vehicles_[i].position(), params_.frame_id, stamp));
}

}  // namespace swarm_coverage
