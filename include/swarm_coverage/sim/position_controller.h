/// @file position_controller.h
/// The outer-loop position controller of thesis §6.1: PID on position (eq. 6.2) giving the intermediate control
/// mu, then thrust and roll/pitch setpoints (eq. 6.3). PX4-like use: setters -> update(dt) -> getters.
#pragma once

#include <Eigen/Core>

#include "swarm_coverage/sim/controller_gains.h"
#include "swarm_coverage/sim/multirotor_params.h"

namespace swarm_coverage {

/// Which limits the last PositionController::update() had to apply.
struct PositionControlSaturation {
  bool accel_xy = false;  ///< |mu_xy| clipped to max_accel_xy
  bool accel_z = false;   ///< mu_z clipped to [-max_accel_down, max_accel_up]
  bool tilt = false;      ///< horizontal mu reduced to respect max_tilt
  bool thrust = false;    ///< u clipped to [min, max] thrust
  bool any() const { return accel_xy || accel_z || tilt || thrust; }
};

/// Position PID (thesis eq. 6.2) and thrust/attitude setpoint generation (eq. 6.3), world frame z up.
///
/// Eq. 6.2 per axis: mu = -Kp (x - x_d) - Ki integral(x - x_d) dt - Kd (v - v_d). Anti-windup: the error is
/// integrated only while it is smaller than `integral_zone`, the integral is bounded (`integral_limit`), and it is
/// frozen on an axis whose output is clipped in the direction the integral would push it. mu is then limited: |mu_z| by
/// max_accel_up/down (and mu_z > -0.9 g so thrust stays upward), |mu_xy| by max_accel_xy and by the tilt limit
/// (vertical has priority), and u to the thrust limits (reducing the horizontal part first).
///
/// Eq. 6.3 as implemented (the thesis's printed formula is garbled; this is its derivation). With
/// R = Rz(psi) Ry(theta) Rx(phi) and the requirement u R e3 = m (mu + g e3):
///   u       = m sqrt(mu_x^2 + mu_y^2 + (mu_z + g)^2)
///   phi_d   = asin( m (mu_x sin psi_d - mu_y cos psi_d) / u )
///   theta_d = atan( (mu_x cos psi_d + mu_y sin psi_d) / (mu_z + g) )
/// i.e. the thesis's theta_d denominator "mu_x + g" is mu_z + g, the factor m belongs inside the asin (u
/// carries m), and the theta_d numerator has "+ mu_y sin psi_d" (the thesis prints "-"; both agree at psi_d = 0).
/// psi_d is the target yaw (0 unless set).
class PositionController {
 public:
  /// @throw std::invalid_argument if `vehicle` or `gains` is invalid.
  explicit PositionController(const MultirotorParams& vehicle,
                              const PositionControllerGains& gains = PositionControllerGains());

  /// @throw std::invalid_argument if `gains` is invalid (see validate()).
  void setGains(const PositionControllerGains& gains);
  const PositionControllerGains& gains() const { return gains_; }

  /// Current position [m] and velocity [m/s], world frame.
  void setState(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity);
  /// Target position [m], heading psi_d [rad] and feed-forward velocity v_d [m/s] (eq. 6.2), world frame.
  void setTarget(const Eigen::Vector3d& position, double yaw = 0.0,
                 const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero());
  const Eigen::Vector3d& target() const { return target_position_; }

  /// Runs one control step of dt [s]. Returns false if any limit was hit (see saturation()).
  /// @throw std::invalid_argument unless dt > 0.
  bool update(double dt);

  /// Clears the integral of eq. 6.2 (e.g. when a crashed vehicle is reset).
  void resetIntegral() { integral_.setZero(); }

  /// The integral of the position error in eq. 6.2 [m s].
  const Eigen::Vector3d& integral() const { return integral_; }

  /// Collective thrust setpoint u [N].
  double getThrust() const { return thrust_; }
  /// Attitude setpoint (roll phi_d, pitch theta_d, yaw psi_d) [rad] for the inner loop.
  const Eigen::Vector3d& getAttitudeSetpoint() const { return attitude_setpoint_; }
  /// The limited intermediate control mu [m/s^2].
  const Eigen::Vector3d& getMu() const { return mu_; }
  /// The limits the last update() applied.
  const PositionControlSaturation& saturation() const { return saturation_; }

 private:
  MultirotorParams vehicle_;
  PositionControllerGains gains_;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d target_velocity_ = Eigen::Vector3d::Zero();
  double target_yaw_ = 0.0;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d mu_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d attitude_setpoint_ = Eigen::Vector3d::Zero();
  double thrust_ = 0.0;
  PositionControlSaturation saturation_;
};

}  // namespace swarm_coverage
