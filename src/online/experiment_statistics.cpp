#include "swarm_coverage/online/experiment_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace swarm_coverage {

namespace {

/// The continued fraction 1 / (1 + d1 / (1 + d2 / (1 + ...))) of I_x(a, b) (modified Lentz).
double betaContinuedFraction(double a, double b, double x) {
  const double tiny = 1e-300;
  double f = tiny, c = f, d = 0.0;
  for (int j = 1; j <= 10000; ++j) {
    double aj;
    if (j == 1) {
      aj = 1.0;
    } else {
      const int k = j - 1;  // d_k
      const int m = k / 2;
      if (k % 2 == 1)
        aj = -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1));
      else
        aj = m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m));
    }
    d = 1.0 + aj * d;
    if (std::fabs(d) < tiny) d = tiny;
    d = 1.0 / d;
    c = 1.0 + aj / c;
    if (std::fabs(c) < tiny) c = tiny;
    const double delta = c * d;
    f *= delta;
    if (std::fabs(delta - 1.0) < 1e-15) break;
  }
  return f;
}

}  // namespace

double regularizedIncompleteBeta(double a, double b, double x) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0) || !(x <= 1.0))
    throw std::invalid_argument("regularizedIncompleteBeta: need a > 0, b > 0, 0 <= x <= 1");
  if (x == 0.0) return 0.0;
  if (x == 1.0) return 1.0;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1.0) / (a + b + 2.0)) return std::exp(log_front) * betaContinuedFraction(a, b, x) / a;
  return 1.0 - std::exp(log_front) * betaContinuedFraction(b, a, 1.0 - x) / b;
}

double studentTCdf(double t, double dof) {
  if (!(dof > 0.0)) throw std::invalid_argument("studentTCdf: dof must be positive");
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  const double tail = 0.5 * regularizedIncompleteBeta(0.5 * dof, 0.5, dof / (dof + t * t));
  return t > 0.0 ? 1.0 - tail : tail;
}

double studentTQuantile(double p, double dof) {
  if (!(p > 0.0) || !(p < 1.0) || !(dof > 0.0))
    throw std::invalid_argument("studentTQuantile: need 0 < p < 1 and dof > 0");
  if (p < 0.5) return -studentTQuantile(1.0 - p, dof);
  double lo = 0.0, hi = 1.0;
  while (studentTCdf(hi, dof) < p) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e300) return std::numeric_limits<double>::infinity();
  }
  for (int i = 0; i < 200 && hi - lo > 1e-13 * std::max(1.0, hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (studentTCdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SampleSummary summarize(const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument("summarize: no values");
  SampleSummary s;
  s.n = static_cast<int>(values.size());
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / s.n;
  if (s.n < 2) return s;
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.stddev = std::sqrt(squares / (s.n - 1));
  s.ci95_half = studentTQuantile(0.975, s.n - 1) * s.stddev / std::sqrt(static_cast<double>(s.n));
  return s;
}

std::vector<double> robotCountLoss(const std::vector<RobotCountIndexes>& rows, const LossWeights& weights) {
  if (rows.empty()) throw std::invalid_argument("robotCountLoss: no rows");
  if (weights.max_length < 0 || weights.total_length < 0 || weights.std_length < 0)
    throw std::invalid_argument("robotCountLoss: negative weight");
  double max_max = 0.0, max_total = 0.0, max_std = 0.0;
  for (const RobotCountIndexes& r : rows) {
    if (r.max_length < 0 || r.total_length < 0 || r.std_length < 0)
      throw std::invalid_argument("robotCountLoss: negative index");
    max_max = std::max(max_max, r.max_length);
    max_total = std::max(max_total, r.total_length);
    max_std = std::max(max_std, r.std_length);
  }
  auto normalised = [](double v, double largest) { return largest > 0.0 ? v / largest : 0.0; };
  std::vector<double> loss;
  loss.reserve(rows.size());
  for (const RobotCountIndexes& r : rows)
    loss.push_back(weights.max_length * normalised(r.max_length, max_max) +
                   weights.total_length * normalised(r.total_length, max_total) +
                   weights.std_length * normalised(r.std_length, max_std));
  return loss;
}

int bestRobotCount(const std::vector<RobotCountIndexes>& rows, const LossWeights& weights) {
  const std::vector<double> loss = robotCountLoss(rows, weights);
  std::size_t best = 0;
  for (std::size_t i = 1; i < loss.size(); ++i)
    if (loss[i] < loss[best]) best = i;
  return rows[best].robots;
}

}  // namespace swarm_coverage
