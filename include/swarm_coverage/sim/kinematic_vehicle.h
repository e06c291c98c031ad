/// @file kinematic_vehicle.h
/// The fast vehicle stand-in of `sim:=kinematic` (the kinematic_vehicle node is a thin ROS layer over it): flies
/// straight at a set speed to the last target. No dynamics, no collisions.
#pragma once

#include <Eigen/Core>

namespace swarm_coverage {

/// Straight-line flight at constant speed: setTarget(), then update(dt) per step, then position().
class KinematicVehicle {
 public:
  /// Starts at rest at `position` [m], its target there too. @throw std::invalid_argument unless speed [m/s] > 0
  /// and finite.
  KinematicVehicle(const Eigen::Vector3d& position, double speed);

  void setTarget(const Eigen::Vector3d& target) { target_ = target; }
  /// Moves min(speed * dt, distance to target) towards the target [m]; dt [s] <= 0 does nothing.
  void update(double dt);

  const Eigen::Vector3d& position() const { return position_; }
  const Eigen::Vector3d& target() const { return target_; }
  double speed() const { return speed_; }

 private:
  Eigen::Vector3d position_;
  Eigen::Vector3d target_;
  double speed_;
};

}  // namespace swarm_coverage
