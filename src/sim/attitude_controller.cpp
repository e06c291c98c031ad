#include "swarm_coverage/sim/attitude_controller.h"

#include <cmath>
#include <stdexcept>

namespace swarm_coverage {

Eigen::Matrix3d rotationFromEuler(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d eulerFromRotation(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::max(-1.0, std::min(1.0, -r(2, 0))));
  return Eigen::Vector3d(std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0)));
}

AttitudeController::AttitudeController(const MultirotorParams& vehicle, const AttitudeControllerGains& gains)
    : inertia_(vehicle.inertia) {
  validate(vehicle);
  setGains(gains);
}

void AttitudeController::setGains(const AttitudeControllerGains& gains) {
  validate(gains);
  gains_ = gains;
}

void AttitudeController::setState(const Eigen::Quaterniond& orientation, const Eigen::Vector3d& body_rates) {
  rotation_ = orientation.normalized().toRotationMatrix();
  body_rates_ = body_rates;
}

void AttitudeController::setSetpoint(const Eigen::Vector3d& roll_pitch_yaw) {
  rotation_setpoint_ = rotationFromEuler(roll_pitch_yaw);
}

bool AttitudeController::update(double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("AttitudeController::update: dt must be positive");
  const Eigen::Matrix3d e =
      0.5 * (rotation_setpoint_.transpose() * rotation_ - rotation_.transpose() * rotation_setpoint_);
  error_ << e(2, 1), e(0, 2), e(1, 0);
  const Eigen::Vector3d accel = -gains_.kp.cwiseProduct(error_) - gains_.kd.cwiseProduct(body_rates_);
  const Eigen::Vector3d momentum = inertia_.cwiseProduct(body_rates_);
  torque_ = inertia_.cwiseProduct(accel) + body_rates_.cross(momentum);
  return true;
}

}  // namespace swarm_coverage
