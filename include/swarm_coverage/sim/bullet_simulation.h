/// @file bullet_simulation.h
/// The bookkeeping of the Bullet simulator node without ROS (issue 6 part 4): one SimWorld with every vehicle,
/// their trails, their physical cell visits and the end-of-run pictures. ROS-free;
/// the node (bullet_sim_node.h) only adds topics, /clock and the pacing.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/sim/flight_recorder.h"
#include "swarm_coverage/sim/scene_renderer.h"
#include "swarm_coverage/sim/sim_world.h"

namespace swarm_coverage {

/// Where vehicle i of a run spawns: above the centre of starts[i] at height z + i * z_step [m] (the flight
/// heights robot.launch gives the quad nodes), so robots sharing a start hover in a stack.
/// @throw std::out_of_range for a start outside the map.
std::vector<Eigen::Vector3d> spawnPositions(const GridMap& map, const std::vector<VertexId>& starts, double z,
                                            double z_step);

/// A simulated run: the vehicles of a SimWorld flown to the targets given, with what the report and the
/// pictures need. Sub-targets (thesis §2.1) are NOT made here: the coverage nodes' WaypointPlanner already sends
/// the current sub-target as the target, and the simulator flies straight to whatever target it receives.
///
/// Trails and visits are a FlightRecorder's (flight_recorder.h), fed the spawn points and then every vehicle's
/// position after each advance: a point every trail_spacing, and a visit each time a vehicle enters a cell (its
/// spawn cell once), used for the heat map. Crashed vehicles (SimWorld collisions) stop recording.
class BulletSimulation {
 public:
  /// @param spawns one position per vehicle [m] (see spawnPositions); @param trail_spacing [m] > 0.
  /// @throw std::invalid_argument for bad world parameters, a spawn inside a building or another vehicle, or a
  /// non-positive trail_spacing.
  BulletSimulation(const GridMap& map, const SimWorldParams& params, const std::vector<Eigen::Vector3d>& spawns,
                   double trail_spacing = 0.05);

  int vehicleCount() const { return world_.vehicleCount(); }
  /// The point vehicle i flies to [m] and its heading [rad]. Ignored for a crashed vehicle.
  /// @throw std::out_of_range for a bad index.
  void setTarget(int i, const Eigen::Vector3d& target, double yaw = 0.0);
  /// Advances the world by dt [s] (SimWorld::step) and records trails and visits once at its end.
  /// Returns the collision events that happened during this call. @throw std::invalid_argument for dt < 0.
  std::vector<CollisionEvent> advance(double dt);

  /// Simulated time since the start [s].
  double time() const { return world_.time(); }
  /// @throw std::out_of_range for a bad index.
  VehicleState state(int i) const { return world_.vehicleState(i); }
  /// Crashed (disabled) vehicles so far.
  int collisions() const { return world_.crashedCount(); }
  const SimWorld& world() const { return world_; }

  /// Trails, current positions and visit counts (size map.cellCount()) for SceneRenderer.
  SceneState sceneState() const;
  /// Cell entries per cell id (see the class comment).
  const std::vector<int>& visits() const { return flights_.visits(); }

  /// Renders the end-of-run pictures into `folder` (SceneRenderer::writeImages: top_view.png,
  /// perspective_view.png, heat_map.png) and returns their paths. The renderer is made on first use and kept.
  /// @throw RenderError if the renderer cannot be made ("cannot make the renderer: ...") or OpenGL fails,
  /// FileWriteError if a picture cannot be written (then none is).
  std::vector<std::string> writeImages(const std::string& folder);
  /// One video frame (SceneRenderer::writeFrame: folder/frame_%05d.png); returns its path. @throw as writeImages.
  std::string writeFrame(const std::string& folder, int index);

 private:
  void record();
  SceneRenderer& renderer();
  static double checkedSpacing(double trail_spacing);

  GridMap map_;
  SimWorld world_;
  FlightRecorder flights_;
  std::unique_ptr<SceneRenderer> renderer_;
};

}  // namespace swarm_coverage
