#include "swarm_coverage/sim/bullet_simulation.h"

#include <cmath>
#include <stdexcept>

namespace swarm_coverage {

std::vector<Eigen::Vector3d> spawnPositions(const GridMap& map, const std::vector<VertexId>& starts, double z,
                                            double z_step) {
  std::vector<Eigen::Vector3d> spawns;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const VertexId v = starts[i];
    if (!map.contains(v)) throw std::out_of_range("spawnPositions: start " + std::to_string(v) + " is not a cell");
    spawns.emplace_back(map.cellCenterX(v), map.cellCenterY(v), z + static_cast<double>(i) * z_step);
  }
  return spawns;
}

BulletSimulation::BulletSimulation(const GridMap& map, const SimWorldParams& params,
                                   const std::vector<Eigen::Vector3d>& spawns, double trail_spacing)
    : map_(map),
      world_(map, params),
      trail_spacing_(trail_spacing),
      visits_(static_cast<std::size_t>(map.cellCount()), 0) {
  if (!(trail_spacing > 0.0) || !std::isfinite(trail_spacing))
    throw std::invalid_argument("BulletSimulation: trail spacing must be positive");
  for (const Eigen::Vector3d& p : spawns) {
    world_.addVehicle(p.x(), p.y(), p.z());
    trails_.push_back({world_.vehicleState(world_.vehicleCount() - 1).position});
    last_cell_.push_back(map_.cellAt(trails_.back().back().x(), trails_.back().back().y()));
    if (last_cell_.back() >= 0) ++visits_[static_cast<std::size_t>(last_cell_.back())];
  }
}

void BulletSimulation::setTarget(int i, const Eigen::Vector3d& target, double yaw) {
  if (world_.vehicleState(i).crashed) return;
  world_.setTarget(i, target, yaw);
}

std::vector<CollisionEvent> BulletSimulation::advance(double dt) {
  const std::size_t before = world_.collisions().size();
  world_.step(dt);
  record();
  return std::vector<CollisionEvent>(world_.collisions().begin() + static_cast<std::ptrdiff_t>(before),
                                     world_.collisions().end());
}

void BulletSimulation::record() {
  for (int i = 0; i < world_.vehicleCount(); ++i) {
    const VehicleState s = world_.vehicleState(i);
    const auto k = static_cast<std::size_t>(i);
    if (s.crashed) continue;
    if ((s.position - trails_[k].back()).norm() >= trail_spacing_) trails_[k].push_back(s.position);
    const VertexId cell = map_.cellAt(s.position.x(), s.position.y());
    if (cell != last_cell_[k]) {
      if (cell >= 0) ++visits_[static_cast<std::size_t>(cell)];
      last_cell_[k] = cell;
    }
  }
}

SceneState BulletSimulation::sceneState() const {
  SceneState state;
  state.trails = trails_;
  for (int i = 0; i < world_.vehicleCount(); ++i) state.vehicles.push_back(world_.vehicleState(i).position);
  state.visit_counts = visits_;
  return state;
}

bool BulletSimulation::ensureRenderer(std::string* error) {
  if (renderer_) return true;
  try {
    renderer_ = std::make_unique<SceneRenderer>(map_, world_.params().building_height);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = std::string("cannot make the renderer: ") + e.what();
    return false;
  }
}

bool BulletSimulation::writeImages(const std::string& folder, std::vector<std::string>* written, std::string* error) {
  if (!ensureRenderer(error)) return false;
  return renderer_->writeImages(sceneState(), folder, written, error);
}

bool BulletSimulation::writeFrame(const std::string& folder, int index, std::string* error) {
  if (!ensureRenderer(error)) return false;
  return renderer_->writeFrame(sceneState(), folder, index, nullptr, error);
}

}  // namespace swarm_coverage
