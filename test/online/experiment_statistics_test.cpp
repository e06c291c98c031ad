// Statistics of the chapter-5 experiments: Student-t quantiles, confidence intervals, the loss of eq. 5.2.
#include "swarm_coverage/online/experiment_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace swarm_coverage {
namespace {

TEST(IncompleteBeta, MatchesClosedForms) {
  EXPECT_NEAR(regularizedIncompleteBeta(1.0, 1.0, 0.37), 0.37, 1e-14);  // uniform distribution
  // I_x(2, 3) = sum_{j=2}^{4} C(4, j) x^j (1 - x)^(4 - j); at x = 0.3: 0.2646 + 0.0756 + 0.0081.
  EXPECT_NEAR(regularizedIncompleteBeta(2.0, 3.0, 0.3), 0.3483, 1e-13);
  // Arcsine law: I_x(1/2, 1/2) = (2 / pi) asin(sqrt(x)).
  EXPECT_NEAR(regularizedIncompleteBeta(0.5, 0.5, 0.9), 2.0 / M_PI * std::asin(std::sqrt(0.9)), 1e-13);
  EXPECT_EQ(regularizedIncompleteBeta(2.0, 3.0, 0.0), 0.0);
  EXPECT_EQ(regularizedIncompleteBeta(2.0, 3.0, 1.0), 1.0);
  EXPECT_THROW(regularizedIncompleteBeta(0.0, 1.0, 0.5), std::invalid_argument);
  EXPECT_THROW(regularizedIncompleteBeta(1.0, 1.0, 1.5), std::invalid_argument);
}

TEST(StudentT, CdfOfCauchyAndSymmetry) {
  EXPECT_NEAR(studentTCdf(1.0, 1.0), 0.75, 1e-14);  // dof 1 is the Cauchy distribution
  EXPECT_NEAR(studentTCdf(0.0, 7.0), 0.5, 1e-15);
  EXPECT_NEAR(studentTCdf(-2.0, 5.0) + studentTCdf(2.0, 5.0), 1.0, 1e-14);
  EXPECT_THROW(studentTCdf(1.0, 0.0), std::invalid_argument);
}

TEST(StudentT, QuantilesMatchPublishedTables) {
  EXPECT_NEAR(studentTQuantile(0.975, 1), 12.7062047, 1e-6);
  EXPECT_NEAR(studentTQuantile(0.975, 2), 4.3026527, 1e-6);
  EXPECT_NEAR(studentTQuantile(0.975, 4), 2.7764451, 1e-6);  // the thesis's 5 samples
  EXPECT_NEAR(studentTQuantile(0.975, 9), 2.2621572, 1e-6);
  EXPECT_NEAR(studentTQuantile(0.975, 49), 2.0095752, 1e-6);   // 50 samples
  EXPECT_NEAR(studentTQuantile(0.975, 1e6), 1.9599664, 1e-5);  // -> normal 1.959964
  EXPECT_NEAR(studentTQuantile(0.95, 10), 1.8124611, 1e-6);
  EXPECT_NEAR(studentTQuantile(0.025, 5), -2.5705818, 1e-6);
  EXPECT_THROW(studentTQuantile(1.0, 3), std::invalid_argument);
  EXPECT_THROW(studentTQuantile(0.5, -1), std::invalid_argument);
}

TEST(Summarize, MeanStddevAndConfidenceInterval) {
  const SampleSummary s = summarize({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s.n, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.stddev, std::sqrt(32.0 / 7.0), 1e-12);                                 // 2.13809
  EXPECT_NEAR(s.ci95_half, 2.3646243 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0), 1e-6);  // 1.78749
  const SampleSummary one = summarize({3.5});
  EXPECT_DOUBLE_EQ(one.mean, 3.5);
  EXPECT_EQ(one.ci95_half, 0.0);
  const SampleSummary constant = summarize({4, 4, 4});
  EXPECT_EQ(constant.ci95_half, 0.0);
  EXPECT_THROW(summarize({}), std::invalid_argument);
}

// Hand table: R = 1: (10, 10, 0), R = 2: (6, 12, 1), R = 3: (5, 15, 2). Normalised by the column maxima
// (10, 15, 2): max (1, .6, .5), total (2/3, .8, 1), std (0, .5, 1).
const std::vector<RobotCountIndexes> kTable = {{1, 10, 10, 0}, {2, 6, 12, 1}, {3, 5, 15, 2}};

TEST(RobotCountLoss, HandComputedTable) {
  const std::vector<double> loss = robotCountLoss(kTable, LossWeights{1.0, 0.5, 0.05});
  ASSERT_EQ(loss.size(), 3u);
  EXPECT_NEAR(loss[0], 1.0 + 0.5 * 2.0 / 3.0 + 0.0, 1e-12);  // 1.3333
  EXPECT_NEAR(loss[1], 0.6 + 0.4 + 0.025, 1e-12);            // 1.025
  EXPECT_NEAR(loss[2], 0.5 + 0.5 + 0.05, 1e-12);             // 1.05
  EXPECT_EQ(bestRobotCount(kTable, LossWeights{1.0, 0.5, 0.05}), 2);
  EXPECT_EQ(bestRobotCount(kTable, LossWeights{1.0, 0.0, 0.0}), 3);  // completion time only: most robots
  EXPECT_EQ(bestRobotCount(kTable, LossWeights{0.0, 1.0, 0.0}), 1);  // energy only: one robot
  EXPECT_EQ(bestRobotCount(kTable, LossWeights{0.0, 0.0, 1.0}), 1);
}

TEST(RobotCountLoss, TiesGoToTheFewestRobotsAndZeroColumnsStayZero) {
  const std::vector<RobotCountIndexes> flat = {{2, 4, 8, 0}, {3, 4, 8, 0}};
  const std::vector<double> loss = robotCountLoss(flat);
  EXPECT_DOUBLE_EQ(loss[0], loss[1]);
  EXPECT_NEAR(loss[0], 1.0 + 0.5, 1e-12);  // default weights, std column all zero
  EXPECT_EQ(bestRobotCount(flat), 2);
  EXPECT_THROW(robotCountLoss({}), std::invalid_argument);
  EXPECT_THROW(robotCountLoss({{1, -1, 1, 1}}), std::invalid_argument);
  EXPECT_THROW(robotCountLoss(kTable, LossWeights{-1, 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
