// PatrolGRAPH*'s offline phase as a convex flow program (thesis §3.4.1, eq. 3.7; issue 16): the certified
// optimum checked against independent computations (closed forms, brute force, the projected gradient).
#include "swarm_coverage/online/stationary_flow_program.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/online/transition_matrix.h"
#include "online/test_graphs.h"

namespace swarm_coverage {
namespace {

Eigen::VectorXd uniformTarget(const NavigationGraph& g) {
  return Eigen::VectorXd::Constant(g.vertexCount(), 1.0 / g.vertexCount());
}

/// The 5x4 map with dead ends of test_graphs.h.
NavigationGraph deadEnds() { return testing_support::deadEndsGraph(); }

/// ||lambda* - lambda(P)||^2 of a path of 4 cells 0-1-2-3 with p_10 = a, p_21 = b. A walk on a tree is
/// reversible, so detailed balance gives lambda proportional to (a, 1, (1-a)/b, (1-a)(1-b)/b).
double pathOfFourObjective(double a, double b) {
  const double w[4] = {a, 1.0, (1.0 - a) / b, (1.0 - a) * (1.0 - b) / b};
  const double sum = w[0] + w[1] + w[2] + w[3];
  double f = 0.0;
  for (double x : w) f += std::pow(x / sum - 0.25, 2);
  return f;
}

TEST(StationaryFlowProgram, PathOfThreeMatchesTheClosedForm) {
  // Path 0-1-2: lambda = (t/2, 1/2, (1-t)/2) with t = p_10, so the optimum t = 1/2 gives f = 1/24.
  const NavigationGraph g{GridMap(3, 1)};
  const TransitionOptimizationResult r = optimizeTransitionMatrix(g);
  EXPECT_NEAR(r.residual * r.residual, 1.0 / 24.0, 1e-9);
  EXPECT_NEAR(r.p.probability(1, 0), 0.5, 1e-4);
  EXPECT_TRUE(r.certified);
  EXPECT_LE(r.lower_bound, r.residual);
  EXPECT_LT(r.relativeGap(), 1e-6);
  EXPECT_EQ(r.method, "flow-program");
}

TEST(StationaryFlowProgram, PathOfFourMatchesABruteForceSearch) {
  const NavigationGraph g{GridMap(4, 1)};
  for (double eps : {0.1, 0.45}) {  // 0.45 makes the floor active: p in [0.45, 0.55]
    TransitionOptimizerOptions options;
    options.epsilon = eps;
    const TransitionOptimizationResult r = optimizeTransitionMatrix(g, {}, options);
    double best = 1e9;
    const int steps = 2000;
    for (int i = 0; i <= steps; ++i)
      for (int j = 0; j <= steps; ++j)
        best = std::min(best, pathOfFourObjective(eps + (1 - 2 * eps) * i / steps, eps + (1 - 2 * eps) * j / steps));
    const double f = r.residual * r.residual, lower = r.lower_bound * r.lower_bound;
    EXPECT_TRUE(r.certified) << "eps " << eps;
    EXPECT_LE(f, best + 1e-12) << "eps " << eps;         // the program is at least as good as the grid
    EXPECT_NEAR(f, best, 1e-6 * best) << "eps " << eps;  // and the grid's step is fine enough to agree
    EXPECT_LE(lower, best + 1e-15) << "eps " << eps;     // the certificate is a true lower bound
    EXPECT_NEAR(f, pathOfFourObjective(r.p.probability(1, 0), r.p.probability(2, 1)), 1e-12);
  }
}

TEST(StationaryFlowProgram, BoundIsBelowEveryRandomFeasibleMatrix) {
  std::mt19937 rng(16);
  for (const NavigationGraph& g : {deadEnds(), NavigationGraph(loadMap("maps/omega1_6x6.txt"))}) {
    const double eps = 0.1;
    TransitionOptimizerOptions options;
    options.epsilon = eps;
    const TransitionOptimizationResult r = optimizeTransitionMatrix(g, {}, options);
    ASSERT_TRUE(r.certified);
    auto index = r.p.sharedEdgeIndex();
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<double> p(index->directedEdgeCount());
      for (VertexId v : g.vertices()) {
        const int begin = index->offset(v), degree = g.degree(v);
        double sum = 0.0;
        for (int e = begin; e < begin + degree; ++e) sum += p[e] = -std::log(unit(rng) + 1e-300);  // Dirichlet(1)
        for (int e = begin; e < begin + degree; ++e) p[e] = eps + (1.0 - degree * eps) * p[e] / sum;
      }
      const TransitionMatrix random(index, p);
      const double f = (stationaryDistribution(g, random) - uniformTarget(g)).squaredNorm();
      EXPECT_GE(f, r.lower_bound * r.lower_bound) << "trial " << trial;
      EXPECT_GE(f, r.residual * r.residual * (1 - 1e-6)) << "trial " << trial;
    }
  }
}

TEST(StationaryFlowProgram, AgreesWithTheProjectedGradientOnSmallMaps) {
  for (const char* file : {"maps/city_20x20.txt", "maps/omega1_8x8.txt", "maps/omega3_8x8.txt", "maps/free_5x5.txt"}) {
    const NavigationGraph g(loadMap(file));
    TransitionOptimizerOptions options;
    const TransitionOptimizationResult flow = optimizeTransitionMatrix(g, {}, options);
    options.method = OfflinePhaseMethod::kProjectedGradient;
    const TransitionOptimizationResult gradient = optimizeTransitionMatrix(g, {}, options);
    EXPECT_TRUE(flow.certified) << file;
    EXPECT_FALSE(gradient.certified) << file;  // no certificate from a local method
    EXPECT_LE(flow.lower_bound, gradient.residual + 1e-12) << file;
    EXPECT_LE(flow.residual, gradient.residual * (1 + 1e-6) + 1e-12) << file;
    EXPECT_LT(flow.residual, flow.uniform_residual) << file;
  }
}

TEST(StationaryFlowProgram, AttainableTargetIsMetExactly) {
  // 6x6 free grid: equal colour classes, and a P reversible w.r.t. the uniform lambda* exists.
  const NavigationGraph g{GridMap(6, 6)};
  const TransitionOptimizationResult r = optimizeTransitionMatrix(g);
  EXPECT_LT(r.residual, 1e-9);
  EXPECT_TRUE(r.certified);
  EXPECT_TRUE(r.converged);
  EXPECT_GE(r.p.minEdgeProbability(), 0.1 - 1e-12);
}

TEST(StationaryFlowProgram, DualBoundRepairsInfeasibleMultipliers) {
  const NavigationGraph g = deadEnds();
  const EdgeIndex index(g);
  const Eigen::VectorXd target = uniformTarget(g);
  const StationaryFlowSolution s = solveStationaryFlowProgram(g, index, target, 0.1);
  ASSERT_TRUE(s.solved);
  const double bound = stationaryFlowDualBound(g, index, target, 0.1, s.dual);
  EXPECT_NEAR(bound, s.lower_bound_squared, 1e-15);
  // Positive multipliers violate out_i + in_j <= 0; the repaired bound must stay a lower bound.
  const double optimum =
      (stationaryDistribution(g, TransitionMatrix(std::make_shared<const EdgeIndex>(g), s.p)) - target).squaredNorm();
  EXPECT_LE(bound, optimum);
  EXPECT_GT(bound, optimum * (1 - 1e-6));
  StationaryFlowMultipliers bad = s.dual;
  for (std::size_t i = 0; i < bad.out.size(); ++i) bad.out[i] += 1.0 + 0.1 * i;
  EXPECT_LE(stationaryFlowDualBound(g, index, target, 0.1, bad), optimum);
  StationaryFlowMultipliers zero{std::vector<double>(g.vertexCount(), 0.0), std::vector<double>(g.vertexCount(), 0.0)};
  EXPECT_NEAR(stationaryFlowDualBound(g, index, target, 0.1, zero), 0.0, 1e-15);
  EXPECT_THROW(stationaryFlowDualBound(g, index, target, 0.1, StationaryFlowMultipliers{}), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
