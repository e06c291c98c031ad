/// @file attitude_controller.h
/// The inner attitude loop of thesis §6.1: tracks the roll/pitch/yaw setpoint of eq. 6.3 with body torques.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "swarm_coverage/sim/controller_gains.h"
#include "swarm_coverage/sim/multirotor_params.h"

namespace swarm_coverage {

/// Rotation matrix Rz(yaw) Ry(pitch) Rx(roll) of ZYX Euler angles (roll, pitch, yaw) [rad], body to world.
Eigen::Matrix3d rotationFromEuler(const Eigen::Vector3d& roll_pitch_yaw);
/// ZYX Euler angles (roll, pitch, yaw) [rad] of a body-to-world rotation; pitch in [-pi/2, pi/2].
Eigen::Vector3d eulerFromRotation(const Eigen::Matrix3d& rotation);

/// PD attitude control on SO(3): with R the current and R_d the desired body-to-world rotation,
/// e_R = 1/2 vee(R_d^T R - R^T R_d) and tau = J (-Kp e_R - Kd omega) + omega x J omega, omega the body rates.
/// PX4-like use: setState() -> setSetpoint() -> update(dt) -> getTorque().
class AttitudeController {
 public:
  /// @throw std::invalid_argument if `vehicle` or `gains` is invalid.
  explicit AttitudeController(const MultirotorParams& vehicle,
                              const AttitudeControllerGains& gains = AttitudeControllerGains());

  /// @throw std::invalid_argument if `gains` is invalid.
  void setGains(const AttitudeControllerGains& gains);
  const AttitudeControllerGains& gains() const { return gains_; }

  /// Current orientation (body to world) and body angular velocity [rad/s].
  void setState(const Eigen::Quaterniond& orientation, const Eigen::Vector3d& body_rates);
  /// Desired (roll, pitch, yaw) [rad], e.g. PositionController::getAttitudeSetpoint().
  void setSetpoint(const Eigen::Vector3d& roll_pitch_yaw);

  /// Computes the torque. Always true (the torque limits are the rotors', see Multirotor).
  /// @throw std::invalid_argument unless dt > 0.
  bool update(double dt);

  /// Body torque [N m] (FLU body frame).
  const Eigen::Vector3d& getTorque() const { return torque_; }
  /// The attitude error e_R of the last update (small-angle: roll/pitch/yaw errors) [rad].
  const Eigen::Vector3d& getError() const { return error_; }

 private:
  Eigen::Vector3d inertia_;
  AttitudeControllerGains gains_;
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d body_rates_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation_setpoint_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d torque_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d error_ = Eigen::Vector3d::Zero();
};

}  // namespace swarm_coverage
