#include "swarm_coverage/offline/robot_count.h"

#include <gtest/gtest.h>

namespace swarm_coverage {
namespace {

RobotCountRow row(int robots, int max_length, long total, double std_length) {
  RobotCountRow r;
  r.robots = robots;
  r.metrics.max_length = max_length;
  r.metrics.total_length = total;
  r.metrics.std_length = std_length;
  return r;
}

TEST(RobotCount, LossIsTheWeightedSumOfIndexesNormalisedByTheirMaximum) {
  // max: 40 20 16 -> 1, 0.5, 0.4; total: 40 44 60 -> 0.667, 0.733, 1; std: 0 2 4 -> 0, 0.5, 1.
  const RobotCountResult result =
      evaluateRobotCounts({row(1, 40, 40, 0.0), row(2, 20, 44, 2.0), row(3, 16, 60, 4.0)}, RobotCountWeights());
  ASSERT_EQ(result.rows.size(), 3u);
  EXPECT_NEAR(result.rows[0].loss, 1.0 + 0.5 * 40.0 / 60.0, 1e-12);
  EXPECT_NEAR(result.rows[1].loss, 0.5 + 0.5 * 44.0 / 60.0 + 0.1 * 0.5, 1e-12);
  EXPECT_NEAR(result.rows[2].loss, 0.4 + 0.5 + 0.1, 1e-12);
  EXPECT_EQ(result.best_robots, 2);
  // Only lambda_1: the largest count with the shortest longest tour; ties go to fewer robots.
  RobotCountWeights only_max;
  only_max.total_length = 0.0;
  only_max.std_length = 0.0;
  EXPECT_EQ(evaluateRobotCounts({row(1, 40, 40, 0.0), row(2, 16, 44, 2.0), row(3, 16, 60, 4.0)}, only_max).best_robots,
            2);
}

TEST(RobotCount, RejectsBadInput) {
  EXPECT_THROW(evaluateRobotCounts({}, RobotCountWeights()), std::invalid_argument);
  RobotCountWeights negative;
  negative.std_length = -1.0;
  EXPECT_THROW(evaluateRobotCounts({row(1, 2, 2, 0.0)}, negative), std::invalid_argument);
  const NavigationGraph graph(GridMap(3, 3));
  EXPECT_THROW(sweepRobotCount(graph, 0, 0, PlannerAlgorithm::kGreedyFloydWarshallFast, PlannerOptions()),
               std::invalid_argument);
  EXPECT_THROW(sweepRobotCount(graph, 9, 2, PlannerAlgorithm::kGreedyFloydWarshallFast, PlannerOptions()),
               std::invalid_argument);
}

TEST(RobotCount, SweepPlansEveryCountFromOneStart) {
  const NavigationGraph graph(GridMap(5, 5));
  const RobotCountResult result =
      sweepRobotCount(graph, 0, 4, PlannerAlgorithm::kGreedyFloydWarshallFast, PlannerOptions());
  ASSERT_EQ(result.rows.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(result.rows[k].robots, k + 1);
    EXPECT_GE(result.rows[k].metrics.max_length, result.rows[k].lower_bound);
    EXPECT_GE(result.rows[k].metrics.total_length, 24);  // at least one move per vertex besides the start
  }
  // One robot from the corner of a 5x5 grid: 24 cells besides the start, 24 + 1 = 25, even: 26.
  EXPECT_EQ(result.rows[0].lower_bound, 26);
  EXPECT_GE(result.best_robots, 1);
  EXPECT_LE(result.best_robots, 4);
}

}  // namespace
}  // namespace swarm_coverage
