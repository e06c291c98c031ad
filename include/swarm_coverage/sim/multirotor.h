/// @file multirotor.h
/// Rotor allocation and motor lag of a multirotor (thesis eq. 6.1: the thrust u and torque tau it applies).
#pragma once

#include <Eigen/Core>

#include "swarm_coverage/sim/multirotor_params.h"

namespace swarm_coverage {

/// The actuator part of a multirotor: turns a commanded collective thrust u [N] and body torque tau [N m]
/// (the inputs of eq. 6.1) into per-rotor thrust commands (allocation with the pseudo-inverse of the rotor
/// geometry, clipped to [0, max_rotor_thrust]), lags each rotor with a first-order motor model, and gives back
/// the thrust and torque the rotors actually produce. The rigid-body motion itself is integrated by SimWorld.
///
/// Use: setCommand(u, tau) -> update(dt) -> thrust(), torque().
class Multirotor {
 public:
  /// @throw std::invalid_argument if `params` fails validate().
  explicit Multirotor(const MultirotorParams& params);

  const MultirotorParams& params() const { return params_; }

  /// Commanded collective thrust [N] along body z and body torque [N m] (FLU body frame).
  void setCommand(double thrust, const Eigen::Vector3d& torque);
  /// Motors off: commands are ignored and every rotor spins down (a crashed vehicle).
  void setMotorsEnabled(bool enabled) { motors_enabled_ = enabled; }
  /// Sets every rotor's current thrust so they produce `thrust` [N] in total, with no lag transient
  /// (a vehicle that starts hovering). @throw std::invalid_argument if not in [0, maxTotalThrust()].
  void resetRotors(double thrust);

  /// Advances the motor lag by dt [s]. Returns false if the last command had to be clipped to the rotor limits
  /// (the vehicle could not produce it). @throw std::invalid_argument unless dt > 0.
  bool update(double dt);

  /// Collective thrust the rotors produce now [N].
  double thrust() const;
  /// Body torque the rotors produce now [N m].
  Eigen::Vector3d torque() const;
  /// Current per-rotor thrusts [N].
  const Eigen::VectorXd& rotorThrusts() const { return rotor_thrust_; }
  /// Body-frame position of rotor i [m].
  Eigen::Vector3d rotorPosition(int i) const;
  /// Aerodynamic power the rotors take now [W]: the ideal induced power of momentum theory, sum over the rotors
  /// of T_i^(3/2) / sqrt(2 rho A) with A = pi rotor_radius^2 and rho = kAirDensity (Leishman, "Principles of
  /// Helicopter Aerodynamics", ch. 2). Profile drag and motor losses are left out, so it is a lower bound on the
  /// electrical power (a Pelican-class quad hovering: about 80 W).
  double inducedPower() const;
  /// Air density of inducedPower() [kg/m^3] (ISA sea level).
  static constexpr double kAirDensity = 1.225;

 private:
  MultirotorParams params_;
  Eigen::MatrixXd allocation_;          // 4 x n: rotor thrusts -> (u, tau_x, tau_y, tau_z)
  Eigen::MatrixXd allocation_inverse_;  // n x 4 pseudo-inverse
  Eigen::VectorXd rotor_command_;
  Eigen::VectorXd rotor_thrust_;
  bool motors_enabled_ = true;
  bool command_clipped_ = false;
};

}  // namespace swarm_coverage
