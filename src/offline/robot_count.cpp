#include "swarm_coverage/offline/robot_count.h"

#include <algorithm>
#include <stdexcept>

namespace swarm_coverage {

RobotCountResult evaluateRobotCounts(std::vector<RobotCountRow> rows, const RobotCountWeights& weights) {
  if (rows.empty()) throw std::invalid_argument("evaluateRobotCounts: no rows");
  if (weights.max_length < 0.0 || weights.total_length < 0.0 || weights.std_length < 0.0) {
    throw std::invalid_argument("evaluateRobotCounts: weights must be non-negative");
  }
  double max_max = 0.0;
  double max_total = 0.0;
  double max_std = 0.0;
  for (const RobotCountRow& row : rows) {
    max_max = std::max(max_max, static_cast<double>(row.metrics.max_length));
    max_total = std::max(max_total, static_cast<double>(row.metrics.total_length));
    max_std = std::max(max_std, row.metrics.std_length);
  }
  auto normalised = [](double x, double largest) { return largest > 0.0 ? x / largest : 0.0; };
  RobotCountResult result;
  result.weights = weights;
  double best = 0.0;
  for (RobotCountRow& row : rows) {
    row.loss = weights.max_length * normalised(row.metrics.max_length, max_max) +
               weights.total_length * normalised(static_cast<double>(row.metrics.total_length), max_total) +
               weights.std_length * normalised(row.metrics.std_length, max_std);
    if (result.best_robots == 0 || row.loss < best || (row.loss == best && row.robots < result.best_robots)) {
      best = row.loss;
      result.best_robots = row.robots;
    }
  }
  result.rows = std::move(rows);
  return result;
}

RobotCountResult sweepRobotCount(const NavigationGraph& graph, VertexId start, int max_robots,
                                 PlannerAlgorithm algorithm, const PlannerOptions& options,
                                 const RobotCountWeights& weights) {
  if (max_robots < 1) throw std::invalid_argument("sweepRobotCount: max_robots must be >= 1");
  if (!graph.isVertex(start)) throw std::invalid_argument("sweepRobotCount: the start is not a free cell");
  std::vector<RobotCountRow> rows;
  for (int robots = 1; robots <= max_robots; ++robots) {
    const CoveragePlanResult plan = planCoverage(graph, std::vector<VertexId>(robots, start), algorithm, options);
    RobotCountRow row;
    row.robots = robots;
    row.metrics = computePathMetrics(plan.plan.walks);
    row.lower_bound = plan.lower_bound.value;
    rows.push_back(row);
  }
  return evaluateRobotCounts(std::move(rows), weights);
}

}  // namespace swarm_coverage
