#include "swarm_coverage/sim/kinematic_vehicle.h"

#include <cmath>
#include <stdexcept>

namespace swarm_coverage {

KinematicVehicle::KinematicVehicle(const Eigen::Vector3d& position, double speed)
    : position_(position), target_(position), speed_(speed) {
  if (!(speed > 0.0) || !std::isfinite(speed)) throw std::invalid_argument("KinematicVehicle: speed must be positive");
}

void KinematicVehicle::update(double dt) {
  if (!(dt > 0.0)) return;
  const Eigen::Vector3d to_target = target_ - position_;
  const double distance = to_target.norm();
  const double step = speed_ * dt;
  position_ = step >= distance ? target_ : Eigen::Vector3d(position_ + to_target * (step / distance));
}

}  // namespace swarm_coverage
