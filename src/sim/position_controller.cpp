#include "swarm_coverage/sim/position_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swarm_coverage {

PositionController::PositionController(const MultirotorParams& vehicle, const PositionControllerGains& gains)
    : vehicle_(vehicle) {
  validate(vehicle_);
  setGains(gains);
  thrust_ = vehicle_.hoverThrust();
}

void PositionController::setGains(const PositionControllerGains& gains) {
  validate(gains);
  gains_ = gains;
}

void PositionController::setState(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity) {
  position_ = position;
  velocity_ = velocity;
}

void PositionController::setTarget(const Eigen::Vector3d& position, double yaw, const Eigen::Vector3d& velocity) {
  target_position_ = position;
  target_yaw_ = yaw;
  target_velocity_ = velocity;
}

bool PositionController::update(double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("PositionController::update: dt must be positive");
  const double g = vehicle_.gravity;
  const double m = vehicle_.mass;
  saturation_ = PositionControlSaturation();

  // Eq. 6.2 with a bounded integral.
  const Eigen::Vector3d error = position_ - target_position_;
  Eigen::Vector3d integral_candidate = integral_;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(error[i]) < gains_.integral_zone[i]) integral_candidate[i] += error[i] * dt;
  }
  integral_candidate = integral_candidate.cwiseMax(-gains_.integral_limit).cwiseMin(gains_.integral_limit);
  const Eigen::Vector3d raw = -gains_.kp.cwiseProduct(error) - gains_.ki.cwiseProduct(integral_candidate) -
                              gains_.kd.cwiseProduct(velocity_ - target_velocity_);
  Eigen::Vector3d mu = raw;

  // Vertical first: keep the thrust pointing up.
  const double mu_z_min = -std::min(gains_.max_accel_down, 0.9 * g);
  if (mu.z() > gains_.max_accel_up || mu.z() < mu_z_min) {
    mu.z() = std::min(std::max(mu.z(), mu_z_min), gains_.max_accel_up);
    saturation_.accel_z = true;
  }
  // Horizontal: acceleration bound, then the tilt bound given the vertical component.
  auto limitHorizontal = [&mu](double bound) {
    const double h = std::hypot(mu.x(), mu.y());
    if (h <= bound) return false;
    const double scale = bound > 0.0 ? bound / h : 0.0;
    mu.x() *= scale;
    mu.y() *= scale;
    return true;
  };
  saturation_.accel_xy = limitHorizontal(gains_.max_accel_xy);
  saturation_.tilt = limitHorizontal((mu.z() + g) * std::tan(gains_.max_tilt));
  // Thrust bounds: over the maximum, give up horizontal acceleration first, then vertical.
  const double u_max = gains_.max_thrust_ratio * vehicle_.maxTotalThrust();
  const double u_min = gains_.min_thrust_ratio * vehicle_.maxTotalThrust();
  double u = m * std::sqrt(mu.x() * mu.x() + mu.y() * mu.y() + (mu.z() + g) * (mu.z() + g));
  if (u > u_max) {
    saturation_.thrust = true;
    const double a_max = u_max / m;
    if (a_max > mu.z() + g) {
      limitHorizontal(std::sqrt(a_max * a_max - (mu.z() + g) * (mu.z() + g)));
    } else {
      mu.x() = mu.y() = 0.0;
      mu.z() = a_max - g;
    }
    u = u_max;
  }
  // The attitude follows the direction of m (mu + g e3); a minimum-thrust clip only changes the magnitude.
  const double u_direction = u;
  if (u < u_min) {
    saturation_.thrust = true;
    u = u_min;
  }

  // Anti-windup: keep the new integral only on axes whose output is not clipped in the direction it pushes.
  for (int i = 0; i < 3; ++i) {
    const double clipped = raw[i] - mu[i];                                       // > 0: output was cut from above
    const double push = -gains_.ki[i] * (integral_candidate[i] - integral_[i]);  // change of mu due to integration
    if (clipped == 0.0 || clipped * push <= 0.0) integral_[i] = integral_candidate[i];
  }

  // Eq. 6.3 (see the class comment for the reading of the thesis's formula).
  const double psi = target_yaw_;
  const double c = std::cos(psi);
  const double s = std::sin(psi);
  const double sin_phi = std::max(-1.0, std::min(1.0, m * (mu.x() * s - mu.y() * c) / u_direction));
  attitude_setpoint_ << std::asin(sin_phi), std::atan2(mu.x() * c + mu.y() * s, mu.z() + g), psi;
  mu_ = mu;
  thrust_ = u;
  return !saturation_.any();
}

}  // namespace swarm_coverage
