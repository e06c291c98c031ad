/// @file kinematic_vehicles_node.h
/// Every vehicle stand-in of a `sim:=kinematic` run in one node (issue 11), as bullet_sim hosts every Bullet
/// vehicle: N KinematicVehicle (sim/kinematic_vehicle.h), each flying straight at a set speed to the last target
/// received, on one timer. It speaks the topics of N kinematic_vehicle nodes.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>

#include <string>
#include <vector>

#include "swarm_coverage/ros/kinematic_vehicle_node.h"
#include "swarm_coverage/ros/node_params.h"
#include "swarm_coverage/sim/kinematic_vehicle.h"

namespace swarm_coverage {

/// Parameters: ~robots (required, >= 1; vehicle i starts at starts[i]) and those of KinematicMotionParams.
struct KinematicVehiclesParams : KinematicMotionParams {
  int robots = 1;

  /// @throw ParameterError for a missing or bad parameter.
  static KinematicVehiclesParams read(const ParameterReader& params);
};

/// Vehicles 0..robots-1: subscribes every `quad_<i>/target`, publishes every `quad_<i>/pose` at ~rate (latched).
/// Each vehicle's first pose is published in the constructor, so a robot sees where it stands while the clock is
/// still stopped (before the first timer tick).
class KinematicVehiclesNode {
 public:
  /// `node`: the handle of the topics and the timer (a nodelet's getNodeHandle()); parameters from `private_node`.
  /// @throw ParameterError (see KinematicVehiclesParams; also bad map or starts).
  KinematicVehiclesNode(ros::NodeHandle node, ros::NodeHandle private_node);
  explicit KinematicVehiclesNode(ros::NodeHandle private_node)
      : KinematicVehiclesNode(ros::NodeHandle(), private_node) {}
  int exitCode() const { return 0; }

 private:
  void onTimer(const ros::TimerEvent& event);
  void publishPoses(const ros::Time& stamp);

  KinematicVehiclesParams params_;
  std::vector<KinematicVehicle> vehicles_;
  ros::Time last_update_;
  ros::NodeHandle node_;
  std::vector<ros::Publisher> pose_pubs_;
  std::vector<ros::Subscriber> target_subs_;
  ros::Timer timer_;
};

}  // namespace swarm_coverage
