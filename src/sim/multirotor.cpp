#include "swarm_coverage/sim/multirotor.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swarm_coverage {

namespace {

void requirePositive(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("MultirotorParams: ") + name + " must be positive and finite");
  }
}

}  // namespace

void validate(const MultirotorParams& params) {
  requirePositive(params.mass, "mass");
  requirePositive(params.inertia.x(), "inertia.x");
  requirePositive(params.inertia.y(), "inertia.y");
  requirePositive(params.inertia.z(), "inertia.z");
  if (params.rotor_count < 4 || params.rotor_count % 2 != 0) {
    throw std::invalid_argument("MultirotorParams: rotor_count must be even and >= 4");
  }
  requirePositive(params.arm_length, "arm_length");
  if (!std::isfinite(params.first_rotor_angle)) {
    throw std::invalid_argument("MultirotorParams: first_rotor_angle must be finite");
  }
  requirePositive(params.rotor_radius, "rotor_radius");
  requirePositive(params.max_rotor_thrust, "max_rotor_thrust");
  requirePositive(params.moment_constant, "moment_constant");
  requirePositive(params.motor_time_constant_up, "motor_time_constant_up");
  requirePositive(params.motor_time_constant_down, "motor_time_constant_down");
  requirePositive(params.body_half_height, "body_half_height");
  requirePositive(params.gravity, "gravity");
  if (!(params.linear_drag_xy >= 0.0) || !(params.linear_drag_z >= 0.0) || !(params.angular_drag >= 0.0)) {
    throw std::invalid_argument("MultirotorParams: drag coefficients must be >= 0");
  }
  if (params.maxTotalThrust() <= params.hoverThrust()) {
    throw std::invalid_argument("MultirotorParams: the rotors cannot lift the vehicle");
  }
}

Multirotor::Multirotor(const MultirotorParams& params) : params_(params) {
  validate(params_);
  const int n = params_.rotor_count;
  allocation_.resize(4, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = rotorPosition(i);
    // Rotor i pushes f e3 at p: torque p x (f e3) = (p_y f, -p_x f, 0); its drag torque is +-k_m f about z
    // (even rotors spin clockwise seen from above, so their reaction torque is counter-clockwise, +z).
    const double spin = (i % 2 == 0) ? 1.0 : -1.0;
    allocation_.col(i) << 1.0, p.y(), -p.x(), spin * params_.moment_constant;
  }
  allocation_inverse_ = allocation_.completeOrthogonalDecomposition().pseudoInverse();
  rotor_command_ = Eigen::VectorXd::Zero(n);
  rotor_thrust_ = Eigen::VectorXd::Zero(n);
}

Eigen::Vector3d Multirotor::rotorPosition(int i) const {
  const double angle = params_.first_rotor_angle + 2.0 * M_PI * i / params_.rotor_count;
  return Eigen::Vector3d(params_.arm_length * std::cos(angle), params_.arm_length * std::sin(angle), 0.0);
}

void Multirotor::setCommand(double thrust, const Eigen::Vector3d& torque) {
  Eigen::Vector4d wrench(thrust, torque.x(), torque.y(), torque.z());
  Eigen::VectorXd f = allocation_inverse_ * wrench;
  const double f_max = params_.max_rotor_thrust;
  // Torque has priority over collective thrust: shift all rotors by one offset to fit the range if possible,
  // then clip what still does not fit.
  const double lo = f.minCoeff();
  const double hi = f.maxCoeff();
  command_clipped_ = false;
  if (lo < 0.0 || hi > f_max) {
    command_clipped_ = true;
    if (hi - lo <= f_max) {
      f.array() += (lo < 0.0) ? -lo : f_max - hi;
    }
    f = f.cwiseMax(0.0).cwiseMin(f_max);
  }
  rotor_command_ = f;
}

void Multirotor::resetRotors(double thrust) {
  if (!(thrust >= 0.0) || thrust > params_.maxTotalThrust()) {
    throw std::invalid_argument("Multirotor::resetRotors: thrust outside [0, maxTotalThrust]");
  }
  rotor_thrust_.setConstant(thrust / params_.rotor_count);
  rotor_command_ = rotor_thrust_;
}

bool Multirotor::update(double dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("Multirotor::update: dt must be positive");
  const double alpha_up = 1.0 - std::exp(-dt / params_.motor_time_constant_up);
  const double alpha_down = 1.0 - std::exp(-dt / params_.motor_time_constant_down);
  for (int i = 0; i < rotor_thrust_.size(); ++i) {
    const double command = motors_enabled_ ? rotor_command_[i] : 0.0;
    const double alpha = command > rotor_thrust_[i] ? alpha_up : alpha_down;
    rotor_thrust_[i] += alpha * (command - rotor_thrust_[i]);
  }
  return motors_enabled_ ? !command_clipped_ : true;
}

double Multirotor::thrust() const { return rotor_thrust_.sum(); }

double Multirotor::inducedPower() const {
  const double disc_area = M_PI * params_.rotor_radius * params_.rotor_radius;
  const double scale = 1.0 / std::sqrt(2.0 * kAirDensity * disc_area);
  double power = 0.0;
  for (int i = 0; i < rotor_thrust_.size(); ++i) power += std::pow(std::max(0.0, rotor_thrust_[i]), 1.5) * scale;
  return power;
}

Eigen::Vector3d Multirotor::torque() const {
  const Eigen::Vector4d wrench = allocation_ * rotor_thrust_;
  return wrench.tail<3>();
}

}  // namespace swarm_coverage
