#include "swarm_coverage/sim/flight_recorder.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "swarm_coverage/core/file_format_error.h"

namespace swarm_coverage {

FlightRecorder::FlightRecorder(const GridMap& map, double trail_spacing)
    : map_(map), trail_spacing_(trail_spacing), visits_(static_cast<std::size_t>(map.cellCount()), 0) {
  if (!(trail_spacing > 0.0) || !std::isfinite(trail_spacing))
    throw std::invalid_argument("FlightRecorder: trail spacing must be positive");
}

void FlightRecorder::record(int vehicle, const Eigen::Vector3d& position) {
  if (vehicle < 0) throw std::invalid_argument("FlightRecorder: negative vehicle index " + std::to_string(vehicle));
  if (!position.allFinite()) throw std::invalid_argument("FlightRecorder: a position is not finite");
  const auto k = static_cast<std::size_t>(vehicle);
  if (k >= trails_.size()) {
    trails_.resize(k + 1);
    last_.resize(k + 1, Eigen::Vector3d::Constant(std::nan("")));
    last_cell_.resize(k + 1, -1);
  }
  std::vector<Eigen::Vector3d>& trail = trails_[k];
  const bool first = trail.empty();
  if (first || (position - trail.back()).norm() >= trail_spacing_) trail.push_back(position);
  last_[k] = position;
  const VertexId cell = map_.cellAt(position.x(), position.y());
  if (first || cell != last_cell_[k]) {
    if (cell >= 0) ++visits_[static_cast<std::size_t>(cell)];
    last_cell_[k] = cell;
  }
}

SceneState FlightRecorder::sceneState() const {
  SceneState state;
  state.trails = trails_;
  bool every_vehicle_seen = true;
  for (const std::vector<Eigen::Vector3d>& trail : trails_) every_vehicle_seen = every_vehicle_seen && !trail.empty();
  if (every_vehicle_seen) state.vehicles = last_;
  state.visit_counts = visits_;
  return state;
}

FlightRecorder replayPoseLog(const GridMap& map, const std::string& path, double trail_spacing) {
  std::ifstream in(path);
  if (!in) throw FileFormatError(path, 0, "cannot be read");
  FlightRecorder recorder(map, trail_spacing);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    std::istringstream fields(line);
    long long robot = -1;
    Eigen::Vector3d p;
    std::string rest;
    if (!(fields >> robot >> p.x() >> p.y() >> p.z()) || (fields >> rest))
      throw FileFormatError(path, number, "expected 'ROBOT X Y Z', not '" + line + "'");
    if (robot < 0 || robot >= 1000)
      throw FileFormatError(path, number, "robot index " + std::to_string(robot) + " is not in 0..999");
    if (!p.allFinite()) throw FileFormatError(path, number, "a coordinate is not finite");
    recorder.record(static_cast<int>(robot), p);
  }
  if (in.bad()) throw FileFormatError(path, number, "read error");
  return recorder;
}

}  // namespace swarm_coverage
