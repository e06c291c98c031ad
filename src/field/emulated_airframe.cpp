#include "swarm_coverage/field/emulated_airframe.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "swarm_coverage/core/grid_map.h"

namespace swarm_coverage {

namespace {

SimWorldParams airframeWorldParams(double physics_rate) {
  if (!(physics_rate > 0.0) || !std::isfinite(physics_rate))
    throw std::invalid_argument("EmulatedAirframe: physics_rate must be positive and finite");
  SimWorldParams params;
  params.physics_rate = physics_rate;
  return params;
}

}  // namespace

EmulatedAirframe::EmulatedAirframe(double physics_rate)
    // One free cell: no building anywhere; the ground plane is infinite.
    : world_(std::make_unique<SimWorld>(GridMap(1, 1), airframeWorldParams(physics_rate))) {
  world_->addVehicle(0.0, 0.0, 0.0, 0.0);
}

EmulatedAirframe::~EmulatedAirframe() = default;

void EmulatedAirframe::setTarget(const Eigen::Vector3d& position, double yaw) {
  if (!position.allFinite() || !std::isfinite(yaw))
    throw std::invalid_argument("EmulatedAirframe: target must be finite");
  world_->setTarget(0, position, yaw);
}

void EmulatedAirframe::step(double dt) {
  if (!(dt >= 0.0) || !(dt <= 1.0)) throw std::invalid_argument("EmulatedAirframe: dt must be in [0, 1] s");
  world_->step(dt);
}

VehicleState EmulatedAirframe::state() const { return world_->vehicleState(0); }

double EmulatedAirframe::time() const { return world_->time(); }

std::string answerAirframeRequest(EmulatedAirframe* airframe, const std::string& line) {
  std::istringstream in(line);
  std::string verb;
  double dt = 0.0, x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;
  if (!(in >> verb) || verb != "step") return "error expected 'step DT X Y Z YAW'";
  if (!(in >> dt >> x >> y >> z >> yaw)) return "error 'step' needs five numbers: DT X Y Z YAW";
  std::string rest;
  if (in >> rest) return "error unexpected '" + rest + "' after 'step DT X Y Z YAW'";
  try {
    airframe->setTarget(Eigen::Vector3d(x, y, z), yaw);
    airframe->step(dt);
  } catch (const std::invalid_argument& e) {
    return std::string("error ") + e.what();
  }
  const VehicleState s = airframe->state();
  char reply[400];
  std::snprintf(reply, sizeof(reply), "state %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f %d", airframe->time(),
                s.position.x(), s.position.y(), s.position.z(), s.velocity.x(), s.velocity.y(), s.velocity.z(),
                s.roll_pitch_yaw.x(), s.roll_pitch_yaw.y(), s.roll_pitch_yaw.z(), s.crashed ? 1 : 0);
  return reply;
}

}  // namespace swarm_coverage
