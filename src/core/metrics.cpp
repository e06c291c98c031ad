#include "swarm_coverage/core/metrics.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace swarm_coverage {

int pathLength(const Path& path) { return path.empty() ? 0 : static_cast<int>(path.size()) - 1; }

PathMetrics computePathMetrics(const std::vector<Path>& paths) {
  PathMetrics m;
  if (paths.empty()) return m;
  for (const Path& p : paths) {
    m.max_length = std::max(m.max_length, pathLength(p));
    m.total_length += pathLength(p);
  }
  const double mean = static_cast<double>(m.total_length) / paths.size();
  double sum_sq = 0.0;
  for (const Path& p : paths) sum_sq += (pathLength(p) - mean) * (pathLength(p) - mean);
  m.std_length = std::sqrt(sum_sq / paths.size());
  return m;
}

std::vector<int> countVisits(const NavigationGraph& graph, const std::vector<Path>& paths) {
  std::vector<int> visits(graph.cellCount(), 0);
  for (const Path& p : paths) {
    for (VertexId v : p) {
      if (!graph.map().contains(v)) throw std::out_of_range("countVisits: vertex id outside the grid");
      ++visits[v];
    }
  }
  return visits;
}

int countUndercovered(const NavigationGraph& graph, const std::vector<int>& visits, int min_visits) {
  int missing = 0;
  for (VertexId v : graph.vertices()) missing += visits.at(v) < min_visits ? 1 : 0;
  return missing;
}

bool isCoverageComplete(const NavigationGraph& graph, const std::vector<int>& visits, int min_visits) {
  return countUndercovered(graph, visits, min_visits) == 0;
}

std::string describeWalkDefect(const NavigationGraph& graph, const Path& path) {
  std::ostringstream why;
  if (path.empty()) return "the path is empty";
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (!graph.isVertex(path[k])) {
      why << "step " << k << ": " << path[k] << " is not a free cell";
      return why.str();
    }
    if (k > 0 && !graph.adjacent(path[k - 1], path[k])) {
      why << "step " << k << ": " << path[k - 1] << " -> " << path[k] << " is not an edge";
      return why.str();
    }
  }
  return std::string();
}

TrajectoryLength::TrajectoryLength(double min_step_m) : min_step_m_(min_step_m) {
  if (!(min_step_m >= 0.0) || !std::isfinite(min_step_m))
    throw std::invalid_argument("TrajectoryLength: min_step_m must be finite and >= 0");
}

void TrajectoryLength::add(double x, double y, double z) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
    throw std::invalid_argument("TrajectoryLength: non-finite position");
  if (started_) {
    const double step = std::sqrt((x - x_) * (x - x_) + (y - y_) * (y - y_) + (z - z_) * (z - z_));
    if (step < min_step_m_) return;
    metres_ += step;
  }
  started_ = true;
  x_ = x;
  y_ = y;
  z_ = z;
}

}  // namespace swarm_coverage
