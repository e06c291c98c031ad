/// @file experiment_statistics.h
/// Statistics of the chapter-5 experiments: sample mean with a Student-t 95% confidence interval, and the
/// robot-count loss of thesis eq. 5.2 with its minimiser R_best (eq. 5.3).
#pragma once

#include <vector>

namespace swarm_coverage {

/// Regularised incomplete beta function I_x(a, b) (continued fraction, modified Lentz).
/// @throw std::invalid_argument unless a > 0, b > 0 and 0 <= x <= 1.
double regularizedIncompleteBeta(double a, double b, double x);

/// CDF of Student's t distribution with `dof` degrees of freedom at t.
/// @throw std::invalid_argument if dof <= 0.
double studentTCdf(double t, double dof);

/// The p-quantile of Student's t distribution (e.g. p = 0.975, dof = 49 gives 2.0096), found by bisection
/// on studentTCdf to ~1e-12. @throw std::invalid_argument unless 0 < p < 1 and dof > 0.
double studentTQuantile(double p, double dof);

/// Mean and 95% confidence interval of the mean of a sample.
struct SampleSummary {
  int n = 0;               ///< sample size
  double mean = 0.0;       ///< sample mean
  double stddev = 0.0;     ///< sample standard deviation (n - 1 in the denominator; 0 for n = 1)
  double ci95_half = 0.0;  ///< t_{0.975, n-1} * stddev / sqrt(n); 0 for n = 1 (no interval can be given)
};

/// Summarises `values` (mean +- ci95_half is the two-sided 95% Student-t interval of the mean).
/// @throw std::invalid_argument if `values` is empty.
SampleSummary summarize(const std::vector<double>& values);

/// The three performance indexes of one robot count (thesis §5.2), e.g. means over samples.
struct RobotCountIndexes {
  int robots = 0;             ///< R
  double max_length = 0.0;    ///< max_i l_i
  double total_length = 0.0;  ///< sum_i l_i
  double std_length = 0.0;    ///< sigma(l_i)
};

/// The lambda weights of eq. 5.2. The thesis gives no values, only their order: lambda_1 (completion time)
/// first, lambda_2 (energy) second, lambda_3 "very small" for the online algorithms. Defaults: 1, 0.5, 0.05.
struct LossWeights {
  double max_length = 1.0;    ///< lambda_1
  double total_length = 0.5;  ///< lambda_2
  double std_length = 0.05;   ///< lambda_3
};

/// The loss L_R of eq. 5.2 for every row: lambda_1 max_N + lambda_2 sum_N + lambda_3 sigma_N, where index_N
/// is the index divided by its largest value over all rows (so each normalised index is in [0, 1]; an index
/// that is 0 in every row stays 0). Thesis ambiguity: "after normalising" is not defined further; division by
/// the maximum over R is our reading (it is what makes the curves of Figs. 5.6-5.8 end at or below 1).
/// @throw std::invalid_argument for no rows or a negative index or weight.
std::vector<double> robotCountLoss(const std::vector<RobotCountIndexes>& rows, const LossWeights& weights = {});

/// R_best of eq. 5.3: the `robots` of the row with the smallest loss (the first such row on a tie).
/// @throw std::invalid_argument as robotCountLoss.
int bestRobotCount(const std::vector<RobotCountIndexes>& rows, const LossWeights& weights = {});

}  // namespace swarm_coverage
