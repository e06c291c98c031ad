#include "swarm_coverage/sim/sim_world.h"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "swarm_coverage/core/seeded_random.h"
#include "swarm_coverage/sim/attitude_controller.h"
#include "swarm_coverage/sim/multirotor.h"

namespace swarm_coverage {

namespace {

constexpr int kBuildingIndex = -2;
constexpr int kGroundIndex = -3;

btVector3 toBt(const Eigen::Vector3d& v) {
  return btVector3(static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z()));
}

Eigen::Vector3d toEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

Eigen::Quaterniond toEigen(const btQuaternion& q) { return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()); }

}  // namespace

struct SimWorld::Impl {
  struct Vehicle {
    Vehicle(const MultirotorParams& vehicle, const ControllerGains& gains)
        : multirotor(vehicle),
          position_controller(vehicle, gains.position),
          attitude_controller(vehicle, gains.attitude),
          shape(std::make_unique<btCylinderShapeZ>(btVector3(static_cast<btScalar>(vehicle.collisionRadius()),
                                                             static_cast<btScalar>(vehicle.collisionRadius()),
                                                             static_cast<btScalar>(vehicle.body_half_height)))) {}
    const MultirotorParams& params() const { return multirotor.params(); }
    Multirotor multirotor;
    PositionController position_controller;
    AttitudeController attitude_controller;
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
    double target_yaw = 0.0;
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btDefaultMotionState> motion_state;
    std::unique_ptr<btRigidBody> body;
    bool crashed = false;
    long saturated_steps = 0;
    double rotor_energy = 0.0;  // integral of Multirotor::inducedPower() over the fixed steps [J]
    Eigen::Vector3d velocity_before_step = Eigen::Vector3d::Zero();  // the contact solver changes it
  };

  Impl(const GridMap& grid, const SimWorldParams& p)
      : map(grid), params(p), dispatcher(&collision_configuration), rng(p.seed) {}

  ~Impl() {
    // Bodies out of the world before anything they point to goes.
    for (auto& v : vehicles) world->removeRigidBody(v->body.get());
    for (auto& b : static_bodies) world->removeRigidBody(b.get());
  }

  const GridMap map;
  SimWorldParams params;
  double step_size = 0.0;
  btDefaultCollisionConfiguration collision_configuration;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::unique_ptr<btCollisionShape> ground_shape;
  std::unique_ptr<btCollisionShape> building_shape;
  std::vector<std::unique_ptr<btDefaultMotionState>> static_states;
  std::vector<std::unique_ptr<btRigidBody>> static_bodies;
  std::vector<std::unique_ptr<Vehicle>> vehicles;
  std::vector<CollisionEvent> collisions;
  int crashed_count = 0;
  long steps = 0;
  double pending = 0.0;
  Eigen::Vector3d gust = Eigen::Vector3d::Zero();
  SeededRandom rng;

  void addStatic(btCollisionShape* shape, const btVector3& origin, int index) {
    btTransform transform;
    transform.setIdentity();
    transform.setOrigin(origin);
    static_states.push_back(std::make_unique<btDefaultMotionState>(transform));
    btRigidBody::btRigidBodyConstructionInfo info(0.0, static_states.back().get(), shape);
    info.m_friction = 0.8;
    info.m_restitution = 0.1;
    static_bodies.push_back(std::make_unique<btRigidBody>(info));
    static_bodies.back()->setUserIndex(index);
    world->addRigidBody(static_bodies.back().get());
  }

  Vehicle& vehicle(int i) const {
    if (i < 0 || i >= static_cast<int>(vehicles.size())) {
      throw std::out_of_range("SimWorld: no vehicle " + std::to_string(i));
    }
    return *vehicles[i];
  }

  Eigen::Vector3d wind() const {
    return params.wind.enabled ? Eigen::Vector3d(params.wind.mean + gust) : Eigen::Vector3d::Zero();
  }

  void crash(int i, ContactKind kind, int other) {
    Vehicle& v = *vehicles[i];
    if (v.crashed) return;
    v.crashed = true;
    v.multirotor.setMotorsEnabled(false);
    ++crashed_count;
    CollisionEvent event;
    event.time = steps * step_size;
    event.vehicle = i;
    event.kind = kind;
    event.other_vehicle = other;
    event.position = toEigen(v.body->getCenterOfMassPosition());
    collisions.push_back(event);
  }

  void controlAndApplyForces(Vehicle& v) {
    const btTransform& transform = v.body->getCenterOfMassTransform();
    const Eigen::Quaterniond q = toEigen(transform.getRotation());
    const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
    const Eigen::Vector3d position = toEigen(transform.getOrigin());
    const Eigen::Vector3d velocity = toEigen(v.body->getLinearVelocity());
    v.velocity_before_step = velocity;
    const Eigen::Vector3d body_rates = r.transpose() * toEigen(v.body->getAngularVelocity());
    if (!v.crashed) {
      v.position_controller.setState(position, velocity);
      v.position_controller.setTarget(v.target, v.target_yaw);
      if (!v.position_controller.update(step_size)) ++v.saturated_steps;
      v.attitude_controller.setState(q, body_rates);
      v.attitude_controller.setSetpoint(v.position_controller.getAttitudeSetpoint());
      v.attitude_controller.update(step_size);
      v.multirotor.setCommand(v.position_controller.getThrust(), v.attitude_controller.getTorque());
    }
    v.multirotor.update(step_size);
    v.rotor_energy += v.multirotor.inducedPower() * step_size;
    const MultirotorParams& mp = v.params();
    const Eigen::Vector3d airspeed = velocity - wind();
    const Eigen::Vector3d drag(-mp.linear_drag_xy * airspeed.x(), -mp.linear_drag_xy * airspeed.y(),
                               -mp.linear_drag_z * airspeed.z());
    const Eigen::Vector3d force = r.col(2) * v.multirotor.thrust() + drag;
    const Eigen::Vector3d torque = r * (v.multirotor.torque() - mp.angular_drag * body_rates);
    v.body->applyCentralForce(toBt(force));
    v.body->applyTorque(toBt(torque));
  }

  void updateGusts() {
    if (!params.wind.enabled) return;
    const double tau = params.wind.gust_time_constant;
    const double decay = std::exp(-step_size / tau);
    const double spread = std::sqrt(1.0 - decay * decay);
    const Eigen::Vector3d sigma(params.wind.gust_stddev, params.wind.gust_stddev, params.wind.gust_stddev_z);
    for (int k = 0; k < 3; ++k) gust[k] = decay * gust[k] + sigma[k] * spread * rng.normal();
  }

  void detectCollisions() {
    const int manifolds = dispatcher.getNumManifolds();
    for (int m = 0; m < manifolds; ++m) {
      const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      bool touching = false;
      for (int c = 0; c < manifold->getNumContacts() && !touching; ++c) {
        touching = manifold->getContactPoint(c).getDistance() <= btScalar(0);
      }
      if (!touching) continue;
      const int a = manifold->getBody0()->getUserIndex();
      const int b = manifold->getBody1()->getUserIndex();
      handleContact(a, b);
      handleContact(b, a);
    }
  }

  // Vehicle `self` (if it is one) touched `other`.
  void handleContact(int self, int other) {
    if (self < 0 || vehicles[self]->crashed) return;
    if (other >= 0) {
      crash(self, ContactKind::kVehicle, other);
    } else if (other == kBuildingIndex) {
      crash(self, ContactKind::kBuilding, -1);
    } else if (other == kGroundIndex) {
      const double speed = vehicles[self]->velocity_before_step.norm();  // impact speed
      if (speed > params.ground_crash_speed) crash(self, ContactKind::kGround, -1);
    }
  }

  void stepOnce() {
    for (auto& v : vehicles) controlAndApplyForces(*v);
    world->stepSimulation(static_cast<btScalar>(step_size), 0);
    ++steps;
    updateGusts();
    detectCollisions();
  }
};

SimWorld::SimWorld(const GridMap& map, const SimWorldParams& params) : impl_(std::make_unique<Impl>(map, params)) {
  if (!(params.physics_rate > 0.0) || !std::isfinite(params.physics_rate)) {
    throw std::invalid_argument("SimWorld: physics_rate must be positive");
  }
  if (!(params.building_height > 0.0) || !std::isfinite(params.building_height)) {
    throw std::invalid_argument("SimWorld: building_height must be positive");
  }
  if (!(params.ground_crash_speed >= 0.0)) throw std::invalid_argument("SimWorld: ground_crash_speed must be >= 0");
  if (params.wind.enabled && (!(params.wind.gust_time_constant > 0.0) || !(params.wind.gust_stddev >= 0.0) ||
                              !(params.wind.gust_stddev_z >= 0.0) || !params.wind.mean.allFinite())) {
    throw std::invalid_argument("SimWorld: bad wind parameters");
  }
  validate(params.vehicle);
  validate(params.gains.position);
  validate(params.gains.attitude);
  Impl& w = *impl_;
  w.step_size = 1.0 / params.physics_rate;
  w.world =
      std::make_unique<btDiscreteDynamicsWorld>(&w.dispatcher, &w.broadphase, &w.solver, &w.collision_configuration);
  w.world->setGravity(btVector3(0, 0, static_cast<btScalar>(-params.vehicle.gravity)));
  w.ground_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
  w.addStatic(w.ground_shape.get(), btVector3(0, 0, 0), kGroundIndex);
  const double half_cell = 0.5 * map.cellSize();
  const double half_height = 0.5 * params.building_height;
  w.building_shape = std::make_unique<btBoxShape>(btVector3(
      static_cast<btScalar>(half_cell), static_cast<btScalar>(half_cell), static_cast<btScalar>(half_height)));
  for (VertexId id = 0; id < map.cellCount(); ++id) {
    if (!map.isBlocked(id)) continue;
    w.addStatic(w.building_shape.get(),
                btVector3(static_cast<btScalar>(map.cellCenterX(id)), static_cast<btScalar>(map.cellCenterY(id)),
                          static_cast<btScalar>(half_height)),
                kBuildingIndex);
  }
}

SimWorld::~SimWorld() = default;

int SimWorld::addVehicle(double x, double y, double z, double yaw) {
  return addVehicle(x, y, z, yaw, impl_->params.vehicle);
}

int SimWorld::addVehicle(double x, double y, double z, double yaw, const MultirotorParams& mp) {
  Impl& w = *impl_;
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(yaw)) {
    throw std::invalid_argument("SimWorld::addVehicle: position must be finite");
  }
  validate(mp);
  if (mp.gravity != w.params.vehicle.gravity) {
    throw std::invalid_argument("SimWorld::addVehicle: the vehicle's gravity differs from the world's");
  }
  const double rest_z = mp.body_half_height + 0.01;
  const bool on_ground = z < rest_z;
  z = std::max(z, rest_z);
  // Overlap with a building: the vehicle's disc against every blocked cell's square under building height.
  const double r = mp.collisionRadius();
  if (z - mp.body_half_height < w.params.building_height && w.map.cellCount() > 0) {
    const double half_cell = 0.5 * w.map.cellSize();
    for (VertexId id = 0; id < w.map.cellCount(); ++id) {
      if (!w.map.isBlocked(id)) continue;
      const double dx = std::max(0.0, std::abs(x - w.map.cellCenterX(id)) - half_cell);
      const double dy = std::max(0.0, std::abs(y - w.map.cellCenterY(id)) - half_cell);
      if (std::hypot(dx, dy) < r) {
        throw std::invalid_argument("SimWorld::addVehicle: vehicle overlaps the building on cell " +
                                    std::to_string(id));
      }
    }
  }
  for (const auto& other : w.vehicles) {
    const btVector3 p = other->body->getCenterOfMassPosition();
    const double rr = r + other->params().collisionRadius();
    const double hh = mp.body_half_height + other->params().body_half_height;
    if (std::hypot(x - p.x(), y - p.y()) < rr && std::abs(z - p.z()) < hh) {
      throw std::invalid_argument("SimWorld::addVehicle: vehicle overlaps another vehicle");
    }
  }

  auto v = std::make_unique<Impl::Vehicle>(mp, w.params.gains);
  btTransform transform;
  transform.setIdentity();
  transform.setOrigin(btVector3(static_cast<btScalar>(x), static_cast<btScalar>(y), static_cast<btScalar>(z)));
  transform.setRotation(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(yaw)));
  v->motion_state = std::make_unique<btDefaultMotionState>(transform);
  const btVector3 inertia = toBt(mp.inertia);
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(mp.mass), v->motion_state.get(), v->shape.get(),
                                                inertia);
  info.m_friction = 0.8;
  info.m_restitution = 0.1;
  v->body = std::make_unique<btRigidBody>(info);
  v->body->setActivationState(DISABLE_DEACTIVATION);
  const int index = static_cast<int>(w.vehicles.size());
  v->body->setUserIndex(index);
  v->target = Eigen::Vector3d(x, y, z);
  v->target_yaw = yaw;
  v->multirotor.resetRotors(on_ground ? 0.0 : mp.hoverThrust());
  w.world->addRigidBody(v->body.get());
  w.vehicles.push_back(std::move(v));
  return index;
}

void SimWorld::setTarget(int i, const Eigen::Vector3d& target, double yaw) {
  Impl::Vehicle& v = impl_->vehicle(i);
  v.target = target;
  v.target_yaw = yaw;
}

void SimWorld::step(double dt) {
  if (!(dt >= 0.0) || !std::isfinite(dt)) throw std::invalid_argument("SimWorld::step: dt must be >= 0 and finite");
  Impl& w = *impl_;
  w.pending += dt;
  const long n = static_cast<long>(std::floor(w.pending / w.step_size + 1e-9));
  w.pending = std::max(0.0, w.pending - n * w.step_size);
  for (long k = 0; k < n; ++k) w.stepOnce();
}

void SimWorld::stepOnce() { impl_->stepOnce(); }

const GridMap& SimWorld::map() const { return impl_->map; }
const SimWorldParams& SimWorld::params() const { return impl_->params; }
double SimWorld::time() const { return impl_->steps * impl_->step_size; }
double SimWorld::fixedStep() const { return impl_->step_size; }
int SimWorld::vehicleCount() const { return static_cast<int>(impl_->vehicles.size()); }
int SimWorld::buildingCount() const { return static_cast<int>(impl_->static_bodies.size()) - 1; }

VehicleState SimWorld::vehicleState(int i) const {
  const Impl::Vehicle& v = impl_->vehicle(i);
  const btTransform& transform = v.body->getCenterOfMassTransform();
  VehicleState s;
  s.position = toEigen(transform.getOrigin());
  s.velocity = toEigen(v.body->getLinearVelocity());
  s.orientation = toEigen(transform.getRotation()).normalized();
  const Eigen::Matrix3d r = s.orientation.toRotationMatrix();
  s.body_rates = r.transpose() * toEigen(v.body->getAngularVelocity());
  s.roll_pitch_yaw = eulerFromRotation(r);
  s.thrust = v.multirotor.thrust();
  s.crashed = v.crashed;
  return s;
}

const PositionController& SimWorld::positionController(int i) const { return impl_->vehicle(i).position_controller; }
long SimWorld::saturatedSteps(int i) const { return impl_->vehicle(i).saturated_steps; }
double SimWorld::rotorEnergy(int i) const { return impl_->vehicle(i).rotor_energy; }
const std::vector<CollisionEvent>& SimWorld::collisions() const { return impl_->collisions; }
int SimWorld::crashedCount() const { return impl_->crashed_count; }
Eigen::Vector3d SimWorld::wind() const { return impl_->wind(); }

}  // namespace swarm_coverage
