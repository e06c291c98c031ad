/// @file controller_gains.h
/// Gains and limits of the position (thesis §6.1, eq. 6.2-6.3) and attitude controllers, and their YAML file.
#pragma once

#include <Eigen/Core>
#include <string>

#include "swarm_coverage/core/flat_yaml.h"

namespace swarm_coverage {

/// Outer loop (eq. 6.2): PID gains per world axis (x, y, z) and the limits applied to its output mu.
struct PositionControllerGains {
  Eigen::Vector3d kp = Eigen::Vector3d(4.0, 4.0, 6.0);              ///< [1/s^2]
  Eigen::Vector3d ki = Eigen::Vector3d(0.4, 0.4, 0.5);              ///< [1/s^3]
  Eigen::Vector3d kd = Eigen::Vector3d(3.2, 3.2, 4.5);              ///< [1/s]
  Eigen::Vector3d integral_limit = Eigen::Vector3d(2.5, 2.5, 1.0);  ///< bound on |integral of error| [m s]
  /// The error is integrated on an axis only while |error| < this (integral separation: no wind-up during a
  /// large step) [m].
  Eigen::Vector3d integral_zone = Eigen::Vector3d(0.3, 0.3, 0.3);
  double max_accel_xy = 8.0;      ///< bound on |(mu_x, mu_y)| [m/s^2]
  double max_accel_up = 5.0;      ///< mu_z <= this [m/s^2]
  double max_accel_down = 5.0;    ///< mu_z >= -this [m/s^2]; must be < g so the thrust stays upward
  double max_tilt = 0.61;         ///< bound on the angle between body z and world z [rad] (35 degrees)
  double min_thrust_ratio = 0.1;  ///< u >= this x MultirotorParams::maxTotalThrust()
  double max_thrust_ratio = 0.9;  ///< u <= this x maxTotalThrust() (headroom left for attitude torques)
};

/// Inner loop: PD on the attitude error, as angular acceleration per radian (kp) and per rad/s (kd), per body
/// axis (roll, pitch, yaw); multiplied by the inertia to give torques.
struct AttitudeControllerGains {
  Eigen::Vector3d kp = Eigen::Vector3d(400.0, 400.0, 60.0);  ///< [1/s^2]
  Eigen::Vector3d kd = Eigen::Vector3d(32.0, 32.0, 16.0);    ///< [1/s]
};

/// Both loops' gains.
struct ControllerGains {
  PositionControllerGains position;
  AttitudeControllerGains attitude;
};

/// @throw std::invalid_argument if a gain is negative or not finite, or a limit is out of range.
void validate(const PositionControllerGains& gains);
/// @throw std::invalid_argument if a gain is negative or not finite.
void validate(const AttitudeControllerGains& gains);

/// Builds gains from flat YAML keys (see config/controller_gains.yaml for the list; every key is required and an
/// unknown key is an error, so a typo cannot silently leave a default in place).
/// Angles in the file are in degrees (`max_tilt_deg`).
/// @throw std::runtime_error on a missing or unknown key; std::invalid_argument on a value out of range.
ControllerGains controllerGainsFrom(const FlatYaml& values);

/// Reads a gains file (flat `key: value` YAML). @throw as readFlatYaml() and controllerGainsFrom().
ControllerGains loadControllerGains(const std::string& path);

}  // namespace swarm_coverage
