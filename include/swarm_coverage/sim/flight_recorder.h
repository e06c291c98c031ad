/// @file flight_recorder.h
/// What a run's pictures need from the vehicles' positions: every vehicle's trail and the cell visits they made
/// physically (issue 13). Fed live by the Bullet simulator (BulletSimulation) and, after the run, by
/// `scripts/replay` from the poses of a recorded bag (replayPoseLog), so both draw the same pictures. ROS-free.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/sim/scene_renderer.h"

namespace swarm_coverage {

/// Trails and physical visits of a set of vehicles on one map.
///
/// Trails: a vehicle's first position starts its trail; later ones are appended when they are >= trail_spacing
/// [m] from the last point kept. Visits: the cell under a vehicle is counted each time the vehicle enters it,
/// its first cell once (positions outside the map count nothing): the physical counterpart of the coverage
/// counts, drawn as the heat map (thesis Figs. 3.2-3.5).
class FlightRecorder {
 public:
  /// @param trail_spacing [m] > 0. @throw std::invalid_argument for a non-positive or non-finite spacing.
  explicit FlightRecorder(const GridMap& map, double trail_spacing = 0.05);

  /// Records vehicle `vehicle`'s position [m, map frame]; vehicles 0..vehicle-1 that have no position yet
  /// exist from then on with empty trails. @throw std::invalid_argument for a negative index or a non-finite
  /// position.
  void record(int vehicle, const Eigen::Vector3d& position);

  /// Vehicles known so far (the highest index recorded + 1).
  int vehicleCount() const { return static_cast<int>(trails_.size()); }
  const std::vector<std::vector<Eigen::Vector3d>>& trails() const { return trails_; }
  /// Cell entries per cell id (size map.cellCount()).
  const std::vector<int>& visits() const { return visits_; }
  /// Trails and visit counts for SceneRenderer, with every vehicle's last position as its marker when every
  /// vehicle has one (else no markers).
  SceneState sceneState() const;

 private:
  GridMap map_;
  double trail_spacing_;
  std::vector<std::vector<Eigen::Vector3d>> trails_;
  std::vector<Eigen::Vector3d> last_;  ///< last position seen per vehicle (not only the kept trail points)
  std::vector<VertexId> last_cell_;
  std::vector<int> visits_;
};

/// Replays a pose log into a FlightRecorder on `map`. The log is text, one position per line in time order,
/// `ROBOT X Y Z` (robot index >= 0, metres in the map frame); blank lines and lines starting with '#' are
/// skipped. @throw FileFormatError (FILE:LINE) for a file that cannot be read or a malformed line.
FlightRecorder replayPoseLog(const GridMap& map, const std::string& path, double trail_spacing = 0.05);

}  // namespace swarm_coverage
