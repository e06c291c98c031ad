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
    : map_(map), world_(map, params), flights_(map, checkedSpacing(trail_spacing)) {
  for (const Eigen::Vector3d& p : spawns) {
    world_.addVehicle(p.x(), p.y(), p.z());
    flights_.record(world_.vehicleCount() - 1, world_.vehicleState(world_.vehicleCount() - 1).position);
  }
}

double BulletSimulation::checkedSpacing(double trail_spacing) {
  if (!(trail_spacing > 0.0) || !std::isfinite(trail_spacing))
    throw std::invalid_argument("BulletSimulation: trail spacing must be positive");
  return trail_spacing;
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
    if (!s.crashed) flights_.record(i, s.position);
  }
}

SceneState BulletSimulation::sceneState() const {
  SceneState state = flights_.sceneState();
  state.vehicles.clear();  // every vehicle where it is now, crashed ones too
  for (int i = 0; i < world_.vehicleCount(); ++i) state.vehicles.push_back(world_.vehicleState(i).position);
  return state;
}

SceneRenderer& BulletSimulation::renderer() {
  if (!renderer_) {
    try {
      renderer_ = std::make_unique<SceneRenderer>(map_, world_.params().building_height);
    } catch (const std::exception& e) {
      throw RenderError(std::string("cannot make the renderer: ") + e.what());
    }
  }
  return *renderer_;
}

std::vector<std::string> BulletSimulation::writeImages(const std::string& folder) {
  return renderer().writeImages(sceneState(), folder);
}

std::string BulletSimulation::writeFrame(const std::string& folder, int index) {
  return renderer().writeFrame(sceneState(), folder, index);
}

}  // namespace swarm_coverage
