/// @file sim_world.h
/// The Bullet physics world of the multirotor simulator: ground, the city's buildings, N multirotors flown by
/// the §6.1 controllers, collision detection (issue 6). No ROS, no clocks: step() advances simulated time.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/sim/controller_gains.h"
#include "swarm_coverage/sim/multirotor_params.h"
#include "swarm_coverage/sim/position_controller.h"

namespace swarm_coverage {

/// Wind: a mean vector plus gusts, a seeded Ornstein-Uhlenbeck process per axis (the same air for every vehicle).
struct WindParams {
  bool enabled = false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  ///< [m/s]
  double gust_stddev = 1.0;                        ///< stationary standard deviation of a horizontal gust [m/s]
  double gust_stddev_z = 0.3;                      ///< same, vertical [m/s]
  double gust_time_constant = 2.0;                 ///< correlation time of gusts [s]
};

/// Everything a SimWorld needs besides the map.
struct SimWorldParams {
  double building_height = 10.0;    ///< height of every building box [m]
  double physics_rate = 1000.0;     ///< fixed integration rate [Hz] (controllers run at the same rate)
  double ground_crash_speed = 2.0;  ///< touching the ground faster than this [m/s] is a crash; slower is landing
  MultirotorParams vehicle;         ///< the default vehicle; its gravity is the world's
  ControllerGains gains;
  WindParams wind;
  std::uint64_t seed = 1;  ///< seeds the wind gusts; same seed and inputs -> same trajectories
};

/// What a crashed vehicle hit.
enum class ContactKind { kBuilding, kVehicle, kGround };

/// A crash: vehicle `vehicle` touched `kind` (vehicle `other_vehicle` when kind == kVehicle, else -1) at time
/// `time` [s] while at `position` [m]. It is then disabled (motors off).
struct CollisionEvent {
  double time = 0.0;
  int vehicle = -1;
  ContactKind kind = ContactKind::kBuilding;
  int other_vehicle = -1;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

/// A vehicle's state, world frame (x east, y north, z up; body FLU).
struct VehicleState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();               ///< [m/s]
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< body to world
  Eigen::Vector3d body_rates = Eigen::Vector3d::Zero();             ///< [rad/s], body frame
  Eigen::Vector3d roll_pitch_yaw = Eigen::Vector3d::Zero();         ///< ZYX Euler angles [rad]
  double thrust = 0.0;                                              ///< collective rotor thrust now [N]
  bool crashed = false;                                             ///< disabled by a collision
};

/// The simulated world. Frame: the map's metric frame (GridMap: cell centres cellCenterX/Y, cellSize), z up,
/// ground plane z = 0. Buildings: one static box per blocked cell, cellSize x cellSize x building_height.
/// Vehicles: Bullet rigid bodies (collision shape: a cylinder of radius collisionRadius() and half height
/// body_half_height around the rotor tips; mass and inertia from MultirotorParams) driven each fixed
/// step by PositionController -> AttitudeController -> Multirotor (allocation, motor lag), with linear drag on the
/// airspeed and rotational drag. Deterministic: Bullet single-threaded with a fixed step, wind from `seed`.
/// Debian's Bullet is built in single precision, so body states are floats: positions resolve to about 1e-5 m at
/// 100 m from the origin (the controllers themselves compute in double).
/// A crash (any contact with a building or another vehicle, or touching the ground faster than
/// ground_crash_speed) turns the vehicle's motors off for good; it then falls and lies on the ground.
///
/// Use: addVehicle() ... -> setTarget(i, p) -> step(dt) -> vehicleState(i), collisions().
class SimWorld {
 public:
  /// @throw std::invalid_argument if a parameter is invalid (rates, heights, vehicle, gains).
  explicit SimWorld(const GridMap& map, const SimWorldParams& params = SimWorldParams());
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  /// Adds a vehicle hovering at (x, y, z) [m] with heading yaw [rad] (motors at hover thrust), holding that point.
  /// z below the collision half height is raised to rest on the ground. Returns its index (0, 1, ...).
  /// @throw std::invalid_argument if the position is not finite or the vehicle would overlap a building or
  /// another vehicle.
  int addVehicle(double x, double y, double z, double yaw = 0.0);
  /// The same with its own vehicle parameters (a mixed Pelican/Firefly swarm, as in thesis ch. 6); the
  /// controller gains are shared (they are per unit mass and inertia). @throw std::invalid_argument as above, if
  /// `vehicle` fails validate(), or if its gravity differs from SimWorldParams::vehicle's.
  int addVehicle(double x, double y, double z, double yaw, const MultirotorParams& vehicle);

  /// The point vehicle i flies to (the thesis's manipulating sphere) [m], heading yaw [rad].
  /// @throw std::out_of_range for a bad index.
  void setTarget(int i, const Eigen::Vector3d& target, double yaw = 0.0);

  /// Advances by dt [s] in fixed steps of fixedStep(); a remainder shorter than a step is carried over to the
  /// next call. @throw std::invalid_argument if dt < 0 or not finite.
  void step(double dt);
  /// Advances exactly one fixed step.
  void stepOnce();

  const GridMap& map() const;            ///< the map the buildings were made from
  const SimWorldParams& params() const;  ///< as given to the constructor
  double time() const;                   ///< simulated time [s]
  double fixedStep() const;              ///< 1 / physics_rate [s]
  int vehicleCount() const;
  int buildingCount() const;

  /// @throw std::out_of_range for a bad index.
  VehicleState vehicleState(int i) const;
  /// The position controller of vehicle i (its saturation() tells whether the last step hit a limit).
  /// @throw std::out_of_range for a bad index.
  const PositionController& positionController(int i) const;
  /// Steps in which vehicle i's position controller hit a limit since it was added. @throw std::out_of_range.
  long saturatedSteps(int i) const;
  /// Energy vehicle i's rotors have taken since it was added [J]: Multirotor::inducedPower() integrated over
  /// the fixed steps (ideal induced power of momentum theory; a lower bound on the battery energy).
  double rotorEnergy(int i) const;

  /// Crashes so far, in order (a vehicle crashes at most once; a vehicle-vehicle crash gives one event each).
  const std::vector<CollisionEvent>& collisions() const;
  /// Number of crashed (disabled) vehicles.
  int crashedCount() const;
  /// Current wind vector [m/s].
  Eigen::Vector3d wind() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarm_coverage
