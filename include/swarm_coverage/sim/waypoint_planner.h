/// @file waypoint_planner.h
/// The inter-vertex way-point planner of thesis §2.1 / Fig. 2.4: vertex -> target in metres, with sub-targets
/// interpolated when the target is farther than CRIT_DIST.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "swarm_coverage/core/grid_map.h"

namespace swarm_coverage {

/// How targets reach the vehicle's controller (thesis §2.1).
enum class ControlMode {
  kSim,    ///< simulator: a target farther than CRIT_DIST is approached through interpolated sub-targets
  kField,  ///< field (AscTec Pelican): the target is sent whole, the on-board controller copes
};

/// Parameters of the way-point planner.
struct WaypointPlannerParams {
  /// CRIT_DIST: the largest spacing of sub-targets [m]. The thesis gives no value; 1.5 m keeps the default
  /// position loop's demand (Kp 4/s^2 x 1.5 m = 6 m/s^2, about 31 degrees of tilt) inside its 8 m/s^2 and
  /// 35 degree limits.
  double crit_dist = 1.5;
  double reach_threshold = 0.2;      ///< the target is reached when dist < this [m]
  double sub_reach_threshold = 0.5;  ///< a sub-target is reached when subDist < this [m]
  ControlMode mode = ControlMode::kSim;
};

/// Thesis §2.1 / Fig. 2.4 without ROS. A target is a vertex (a free cell) placed at the cell centre
/// (GridMap::cellCenterX/Y, so cell size and origin apply) at this robot's flight height z, or any point.
/// In kSim mode, if the vehicle is farther than CRIT_DIST from the target when it is set, the straight segment from
/// the vehicle to the target is split into n = ceil(dist / CRIT_DIST) equal steps; the sub-targets are the n step
/// ends (the last is the target itself), so consecutive sub-targets are dist / n <= CRIT_DIST apart. The commanded
/// point (the thesis's manipulating sphere) is the current sub-target; it advances to the next one when
/// subDist < sub_reach_threshold. In kField mode the commanded point is the target. Either way the target is
/// reached when dist < reach_threshold.
///
/// Use: setTargetVertex(v, position) -> each control step update(position) -> command(), targetReached().
/// The map must outlive the planner.
class WaypointPlanner {
 public:
  /// @throw std::invalid_argument if a threshold or CRIT_DIST is not positive, or flight_height is not finite.
  WaypointPlanner(const GridMap& map, double flight_height, const WaypointPlannerParams& params = {});

  const WaypointPlannerParams& params() const { return params_; }

  /// The target point of vertex v: its cell centre at the flight height [m].
  /// @throw std::out_of_range if v is not a cell of the map.
  Eigen::Vector3d vertexPosition(VertexId v) const;

  /// Heads for vertex v from the vehicle's current position [m].
  /// @throw std::out_of_range if v is not a cell; std::invalid_argument if the cell is blocked.
  void setTargetVertex(VertexId v, const Eigen::Vector3d& position);
  /// Heads for an arbitrary point [m] from the vehicle's current position [m].
  void setTarget(const Eigen::Vector3d& target, const Eigen::Vector3d& position);

  /// Feeds the vehicle's position [m]; advances sub-targets; returns targetReached().
  bool update(const Eigen::Vector3d& position);

  bool hasTarget() const { return has_target_; }
  /// True once dist < reach_threshold after the last setTarget*().
  bool targetReached() const { return reached_; }
  /// The point the position controller should fly to now [m] (the current sub-target, or the target).
  /// Before any target is set: the last position passed in (hold).
  const Eigen::Vector3d& command() const;
  /// The current target [m].
  const Eigen::Vector3d& target() const { return target_; }
  /// The sub-targets of the current target, in flight order (empty if none were needed); the last is the target.
  const std::vector<Eigen::Vector3d>& subTargets() const { return sub_targets_; }
  /// Index into subTargets() of the commanded sub-target.
  int currentSubTarget() const { return current_; }
  /// The vertex of the current target, or -1 when the target was set as a point.
  VertexId targetVertex() const { return target_vertex_; }

 private:
  const GridMap* map_;
  double flight_height_;
  WaypointPlannerParams params_;
  bool has_target_ = false;
  bool reached_ = false;
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d hold_ = Eigen::Vector3d::Zero();
  VertexId target_vertex_ = -1;
  std::vector<Eigen::Vector3d> sub_targets_;
  int current_ = 0;
};

}  // namespace swarm_coverage
