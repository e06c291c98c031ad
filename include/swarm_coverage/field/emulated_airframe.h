/// @file emulated_airframe.h
/// The airframe of the MAVLink vehicle emulator (issue 12): one multirotor of the project's own model (src/sim:
/// PositionController -> AttitudeController -> Multirotor in a SimWorld) flying in its autopilot's local frame,
/// with no buildings (a real autopilot does not know the map either). No ROS, no clocks, no MAVLink.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "swarm_coverage/sim/sim_world.h"

namespace swarm_coverage {

/// One emulated vehicle. Frame: the autopilot's local frame in ENU (x east, y north, z up) [m], origin where it
/// was switched on (its EKF origin), ground plane z = 0. The emulator converts to NED for MAVLink.
///
/// Use: setTarget(p, yaw) -> step(dt) -> state().
class EmulatedAirframe {
 public:
  /// A vehicle resting on the ground at the local origin. physics_rate [Hz] as SimWorldParams::physics_rate.
  /// @throw std::invalid_argument if physics_rate is not positive and finite.
  explicit EmulatedAirframe(double physics_rate = 500.0);
  ~EmulatedAirframe();
  EmulatedAirframe(const EmulatedAirframe&) = delete;
  EmulatedAirframe& operator=(const EmulatedAirframe&) = delete;

  /// The point to fly to [m] (local ENU) and the heading [rad, from east, counter-clockwise].
  /// @throw std::invalid_argument if not finite.
  void setTarget(const Eigen::Vector3d& position, double yaw);
  /// Advances dt [s] (0 <= dt <= 1; a remainder below one physics step is carried over).
  /// @throw std::invalid_argument otherwise.
  void step(double dt);

  /// Position, velocity, attitude now; crashed when it hit the ground too fast.
  VehicleState state() const;
  /// Simulated time [s].
  double time() const;

 private:
  std::unique_ptr<SimWorld> world_;
};

/// The text protocol of the `field_vehicle_model` executable, which the Python emulator drives through a pipe:
/// one request line in, one reply line out.
///   request  "step DT X Y Z YAW"  (DT [s], target X Y Z [m] local ENU, YAW [rad])
///   reply    "state T X Y Z VX VY VZ ROLL PITCH YAW CRASHED"  (T [s], [m], [m/s], [rad], CRASHED 0|1)
///   or       "error REASON" for a line that is not a valid request (the airframe is left as it was).
/// Never throws on bad input.
std::string answerAirframeRequest(EmulatedAirframe* airframe, const std::string& line);

}  // namespace swarm_coverage
