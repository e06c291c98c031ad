#include "swarm_coverage/sim/waypoint_planner.h"

#include <cmath>
#include <stdexcept>

namespace swarm_coverage {

WaypointPlanner::WaypointPlanner(const GridMap& map, double flight_height, const WaypointPlannerParams& params)
    : map_(&map), flight_height_(flight_height), params_(params) {
  if (!std::isfinite(flight_height)) throw std::invalid_argument("WaypointPlanner: flight height must be finite");
  if (!(params.crit_dist > 0.0) || !(params.reach_threshold > 0.0) || !(params.sub_reach_threshold > 0.0) ||
      !std::isfinite(params.crit_dist)) {
    throw std::invalid_argument("WaypointPlanner: CRIT_DIST and the reach thresholds must be positive");
  }
}

Eigen::Vector3d WaypointPlanner::vertexPosition(VertexId v) const {
  if (!map_->contains(v)) throw std::out_of_range("WaypointPlanner: vertex " + std::to_string(v) + " not in map");
  return Eigen::Vector3d(map_->cellCenterX(v), map_->cellCenterY(v), flight_height_);
}

void WaypointPlanner::setTargetVertex(VertexId v, const Eigen::Vector3d& position) {
  const Eigen::Vector3d point = vertexPosition(v);
  if (map_->isBlocked(v)) throw std::invalid_argument("WaypointPlanner: vertex " + std::to_string(v) + " is blocked");
  setTarget(point, position);
  target_vertex_ = v;
}

void WaypointPlanner::setTarget(const Eigen::Vector3d& target, const Eigen::Vector3d& position) {
  target_ = target;
  target_vertex_ = -1;
  has_target_ = true;
  reached_ = false;
  sub_targets_.clear();
  current_ = 0;
  const double dist = (target - position).norm();
  if (params_.mode == ControlMode::kSim && dist > params_.crit_dist) {
    const int steps = static_cast<int>(std::ceil(dist / params_.crit_dist));
    for (int k = 1; k < steps; ++k) sub_targets_.push_back(position + (target - position) * (double(k) / steps));
    sub_targets_.push_back(target);
  }
  update(position);
}

bool WaypointPlanner::update(const Eigen::Vector3d& position) {
  hold_ = position;
  if (!has_target_) return false;
  const double dist = (target_ - position).norm();
  if (dist < params_.reach_threshold) reached_ = true;
  if (reached_) {
    if (!sub_targets_.empty()) current_ = static_cast<int>(sub_targets_.size()) - 1;
    return true;
  }
  // Fig. 2.4: while the target is beyond CRIT_DIST, follow the sub-targets, advancing on subDist < threshold.
  while (current_ + 1 < static_cast<int>(sub_targets_.size()) &&
         (sub_targets_[current_] - position).norm() < params_.sub_reach_threshold) {
    ++current_;
  }
  return false;
}

const Eigen::Vector3d& WaypointPlanner::command() const {
  if (!has_target_) return hold_;
  if (sub_targets_.empty()) return target_;
  return sub_targets_[current_];
}

}  // namespace swarm_coverage
