/// @file robot_count.h
/// The optimal number of robots of thesis §5.2 (eqs. 5.2–5.3) for the offline planners.
#pragma once

#include <vector>

#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/offline/coverage_planner.h"

namespace swarm_coverage {

/// The lambda weights of the loss (eq. 5.2). The thesis gives only their order (lambda_1 on max(l_i) matters
/// most, then lambda_2 on the total, lambda_3 on the spread smallest), not their values; these defaults are
/// our choice in that order.
struct RobotCountWeights {
  double max_length = 1.0;    ///< lambda_1
  double total_length = 0.5;  ///< lambda_2
  double std_length = 0.1;    ///< lambda_3
};

/// One planned robot count.
struct RobotCountRow {
  int robots = 0;
  PathMetrics metrics;
  int lower_bound = 0;
  double loss = 0.0;  ///< L_R of eq. 5.2 (filled by evaluateRobotCounts)
};

/// A sweep over robot counts and its argmin (eq. 5.3).
struct RobotCountResult {
  std::vector<RobotCountRow> rows;
  RobotCountWeights weights;
  int best_robots = 0;  ///< R_best; the smallest count among equal losses
};

/// Computes L_R = lambda_1 max_N + lambda_2 sum_N + lambda_3 std_N for every row, each index normalised by
/// its maximum over the rows (x_N = x / max_R x; 0 when that maximum is 0), and picks R_best = argmin L_R.
/// @throw std::invalid_argument for no rows or a negative weight.
RobotCountResult evaluateRobotCounts(std::vector<RobotCountRow> rows, const RobotCountWeights& weights);

/// Plans with 1..max_robots robots, all starting at `start` (the thesis's setting), and evaluates them.
/// @throw std::invalid_argument if max_robots < 1, `start` is not a vertex, or the planner refuses the map.
RobotCountResult sweepRobotCount(const NavigationGraph& graph, VertexId start, int max_robots,
                                 PlannerAlgorithm algorithm, const PlannerOptions& options,
                                 const RobotCountWeights& weights = RobotCountWeights());

}  // namespace swarm_coverage
