/// @file kinematic_vehicle_node.h
/// The fast vehicle stand-in (`sim:=kinematic`): flies a KinematicVehicle (sim/kinematic_vehicle.h) straight at a
/// set speed to the last target received and publishes its pose. The Bullet simulator speaks the same two topics.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>

#include <memory>
#include <string>

#include "swarm_coverage/ros/node_params.h"
#include "swarm_coverage/ros/run_lifecycle.h"
#include "swarm_coverage/sim/kinematic_vehicle.h"

namespace swarm_coverage {

/// The parameters every kinematic stand-in reads, one vehicle or all: ~map and ~starts (as the quad nodes: a
/// vehicle starts on the ground, z = ~start_z [m] default 0, at the centre of its start), ~speed [m/s] (default
/// 2.0), ~rate [Hz] (pose publishing rate in ROS time, default 20; sim time when /use_sim_time is set), ~frame_id
/// ("map").
struct KinematicMotionParams {
  std::string map_file;
  std::string starts_text;
  double start_z = 0.0;
  double speed = 2.0;
  double rate = 20.0;
  std::string frame_id = "map";

  /// Reads and checks these parameters into *this.
  /// @throw ParameterError for a missing or bad parameter.
  void readMotion(const ParameterReader& params);
};

/// Parameters: ~robot_id (required; its start is starts[robot_id]) and those of KinematicMotionParams.
struct KinematicVehicleParams : KinematicMotionParams {
  int robot_id = 0;

  /// @throw ParameterError for a missing or bad parameter.
  static KinematicVehicleParams read(const ParameterReader& params);
};

/// Vehicle `robot_id`: subscribes `quad_<i>/target`, publishes `quad_<i>/pose` at ~rate of ROS time, latched, the
/// first one at construction (so the robot sees it while the startup gate still holds the clock, issue 11). Exits
/// when the run ends or the master is gone (RunLifecycle).
class KinematicVehicleNode {
 public:
  /// @throw ParameterError (see KinematicVehicleParams; also a robot id without a start in ~starts).
  explicit KinematicVehicleNode(ros::NodeHandle private_node) : KinematicVehicleNode(ros::NodeHandle(), private_node) {}
  /// `node` is the handle of the node's topics, timers and services (a nodelet's getNodeHandle(); the one-arg
  /// form uses the root namespace of the process); the parameters are read from `private_node`.
  KinematicVehicleNode(ros::NodeHandle node, ros::NodeHandle private_node);
  int exitCode() const { return 0; }

 private:
  void onTarget(const geometry_msgs::PoseStamped& target);
  void onTimer(const ros::TimerEvent& event);

  KinematicVehicleParams params_;
  KinematicVehicle vehicle_;
  ros::Time last_update_;
  ros::NodeHandle node_;
  ros::Publisher pose_pub_;
  ros::Subscriber target_sub_;
  ros::Timer timer_;
  std::unique_ptr<RunLifecycle> lifecycle_;
};

}  // namespace swarm_coverage
