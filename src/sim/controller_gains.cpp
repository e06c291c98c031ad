#include "swarm_coverage/sim/controller_gains.h"

#include <cmath>
#include <set>
#include <stdexcept>

namespace swarm_coverage {

namespace {

void requireNonNegative(const Eigen::Vector3d& v, const char* name) {
  if (!v.allFinite() || (v.array() < 0.0).any()) {
    throw std::invalid_argument(std::string("controller gains: ") + name + " must be finite and >= 0");
  }
}

void requirePositive(double v, const char* name) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(std::string("controller gains: ") + name + " must be positive and finite");
  }
}

const char* const kKeys[] = {"position_kp_xy",
                             "position_kp_z",
                             "position_ki_xy",
                             "position_ki_z",
                             "position_kd_xy",
                             "position_kd_z",
                             "position_integral_limit_xy",
                             "position_integral_limit_z",
                             "position_integral_zone_xy",
                             "position_integral_zone_z",
                             "max_accel_xy",
                             "max_accel_up",
                             "max_accel_down",
                             "max_tilt_deg",
                             "min_thrust_ratio",
                             "max_thrust_ratio",
                             "attitude_kp_rp",
                             "attitude_kp_yaw",
                             "attitude_kd_rp",
                             "attitude_kd_yaw"};

}  // namespace

void validate(const PositionControllerGains& gains) {
  requireNonNegative(gains.kp, "kp");
  requireNonNegative(gains.ki, "ki");
  requireNonNegative(gains.kd, "kd");
  requireNonNegative(gains.integral_limit, "integral_limit");
  requireNonNegative(gains.integral_zone, "integral_zone");
  requirePositive(gains.max_accel_xy, "max_accel_xy");
  requirePositive(gains.max_accel_up, "max_accel_up");
  requirePositive(gains.max_accel_down, "max_accel_down");
  requirePositive(gains.max_tilt, "max_tilt");
  if (gains.max_tilt >= M_PI / 2) throw std::invalid_argument("controller gains: max_tilt must be < 90 degrees");
  if (!(gains.min_thrust_ratio >= 0.0) || !(gains.min_thrust_ratio < gains.max_thrust_ratio) ||
      !(gains.max_thrust_ratio <= 1.0)) {
    throw std::invalid_argument("controller gains: need 0 <= min_thrust_ratio < max_thrust_ratio <= 1");
  }
}

void validate(const AttitudeControllerGains& gains) {
  requireNonNegative(gains.kp, "attitude kp");
  requireNonNegative(gains.kd, "attitude kd");
}

ControllerGains controllerGainsFrom(const FlatYaml& values) {
  const std::set<std::string> known(std::begin(kKeys), std::end(kKeys));
  for (const auto& entry : values) {
    if (!known.count(entry.first)) throw std::runtime_error("unknown controller gain key '" + entry.first + "'");
  }
  auto xyz = [&](const std::string& stem) {
    const double xy = requireKey(values, stem + "_xy");
    return Eigen::Vector3d(xy, xy, requireKey(values, stem + "_z"));
  };
  auto rpy = [&](const std::string& stem) {
    const double rp = requireKey(values, stem + "_rp");
    return Eigen::Vector3d(rp, rp, requireKey(values, stem + "_yaw"));
  };
  ControllerGains gains;
  PositionControllerGains& p = gains.position;
  p.kp = xyz("position_kp");
  p.ki = xyz("position_ki");
  p.kd = xyz("position_kd");
  p.integral_limit = xyz("position_integral_limit");
  p.integral_zone = xyz("position_integral_zone");
  p.max_accel_xy = requireKey(values, "max_accel_xy");
  p.max_accel_up = requireKey(values, "max_accel_up");
  p.max_accel_down = requireKey(values, "max_accel_down");
  p.max_tilt = requireKey(values, "max_tilt_deg") * M_PI / 180.0;
  p.min_thrust_ratio = requireKey(values, "min_thrust_ratio");
  p.max_thrust_ratio = requireKey(values, "max_thrust_ratio");
  gains.attitude.kp = rpy("attitude_kp");
  gains.attitude.kd = rpy("attitude_kd");
  validate(gains.position);
  validate(gains.attitude);
  return gains;
}

ControllerGains loadControllerGains(const std::string& path) { return controllerGainsFrom(readFlatYaml(path)); }

}  // namespace swarm_coverage
