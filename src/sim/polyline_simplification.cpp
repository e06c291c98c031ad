#include "swarm_coverage/sim/polyline_simplification.h"

#include <algorithm>

namespace swarm_coverage {

std::vector<std::size_t> simplifyPolyline(const std::vector<Eigen::Vector3d>& line, double tolerance) {
  std::vector<std::size_t> kept;
  if (line.empty()) return kept;
  std::size_t anchor = 0, previous = 0;
  bool has_direction = false;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double reach = 0.0;  // furthest projection onto `direction` so far
  auto aim = [&](std::size_t k) {
    const Eigen::Vector3d v = line[k] - line[anchor];
    reach = v.norm();
    has_direction = reach > tolerance;
    if (has_direction) direction = v / reach;
  };
  kept.push_back(0);
  for (std::size_t k = 1; k < line.size(); ++k) {
    if (!has_direction) {  // still within `tolerance` of the anchor: covered by it
      aim(k);
      previous = k;
      continue;
    }
    const Eigen::Vector3d v = line[k] - line[anchor];
    const double along = v.dot(direction);
    if ((v - along * direction).norm() <= tolerance && along >= reach - tolerance) {
      reach = std::max(reach, along);
      previous = k;
      continue;
    }
    anchor = previous;  // line[k] leaves the strip: the last point inside it becomes a corner
    kept.push_back(anchor);
    aim(k);
    previous = k;
  }
  if (line.size() > 1 && anchor != line.size() - 1) kept.push_back(line.size() - 1);
  return kept;
}

}  // namespace swarm_coverage
