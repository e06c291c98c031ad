// PatrolGRAPH*'s offline phase (thesis §3.4.1, eqs. 3.5-3.10).
#include "swarm_coverage/online/transition_matrix.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "common/shared_maps.h"
#include "common/test_folders.h"
#include "swarm_coverage/core/file_format_error.h"
#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/online/edge_counting.h"
#include "swarm_coverage/online/patrol_graph_star.h"
#include "swarm_coverage/online/swarm_simulator.h"
#include "swarm_coverage/online/online_algorithm.h"
#include "online/test_graphs.h"

namespace swarm_coverage {
namespace {

NavigationGraph ring8() {  // 3x3 with the centre blocked: a cycle of 8
  GridMap map(3, 3);
  map.setBlocked(1, 1, true);
  return NavigationGraph(map);
}

/// The 5x4 map with dead ends of test_graphs.h.
NavigationGraph deadEnds() { return testing_support::deadEndsGraph(); }

void expectFeasible(const NavigationGraph& g, const TransitionMatrix& p, double eps) {
  for (VertexId v : g.vertices()) {
    double sum = 0.0;
    for (VertexId w : g.neighbours(v)) {
      EXPECT_GE(p.probability(v, w), eps - 1e-15) << v << "->" << w;
      sum += p.probability(v, w);
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << v;
  }
}

TEST(StationaryDistribution, UniformPOnAPathIsProportionalToDegree) {
  // Path 0-1-2: degrees 1, 2, 1, so lambda = (1/4, 1/2, 1/4) for the simple random walk (eq. 3.3).
  const NavigationGraph g{GridMap(3, 1)};
  const Eigen::VectorXd lambda = stationaryDistribution(g, TransitionMatrix::uniform(g));
  ASSERT_EQ(lambda.size(), 3);
  EXPECT_NEAR(lambda(0), 0.25, 1e-12);
  EXPECT_NEAR(lambda(1), 0.5, 1e-12);
  EXPECT_NEAR(lambda(2), 0.25, 1e-12);
}

TEST(StationaryDistribution, RejectsDisconnectedGraphs) {
  GridMap map(3, 1);
  map.setBlocked(0, 1, true);
  const NavigationGraph g(map);
  EXPECT_THROW(stationaryDistribution(g, TransitionMatrix::uniform(g)), std::invalid_argument);
  EXPECT_THROW(optimizeTransitionMatrix(g), std::invalid_argument);
}

TEST(TransitionMatrix, ValidatesRows) {
  const NavigationGraph g{GridMap(3, 1)};
  auto index = std::make_shared<const EdgeIndex>(g);
  EXPECT_THROW(TransitionMatrix(index, std::vector<double>(4, 0.5)), std::invalid_argument);  // row of 0 sums 0.5
  EXPECT_THROW(TransitionMatrix(index, std::vector<double>(3, 1.0)), std::invalid_argument);  // wrong size
  EXPECT_NO_THROW(TransitionMatrix(index, {1.0, 0.5, 0.5, 1.0}));
}

TEST(OfflineObjective, GradientMatchesFiniteDifferencesAlongStochasticDirections) {
  const NavigationGraph g = deadEnds();
  const EdgeIndex index(g);
  // A P away from uniform: p proportional to 1 + (edge id mod 3).
  std::vector<double> p(index.directedEdgeCount());
  for (VertexId v : g.vertices()) {
    const int begin = index.offset(v), end = begin + g.degree(v);
    double sum = 0.0;
    for (int e = begin; e < end; ++e) sum += p[e] = 1.0 + e % 3;
    for (int e = begin; e < end; ++e) p[e] /= sum;
  }
  auto shared = std::make_shared<const EdgeIndex>(g);
  const TransitionMatrix base(shared, p);
  std::vector<double> weights(g.vertexCount(), 1.0);
  weights[0] = 4.0;  // a non-uniform target too
  std::vector<double> gradient;
  offlineObjective(g, base, weights, &gradient);
  for (int trial = 0; trial < 5; ++trial) {
    // Direction: in each row of degree >= 2, +1 on one edge and -1 on the next (keeps rows stochastic).
    std::vector<double> d(p.size(), 0.0);
    for (VertexId v : g.vertices()) {
      if (g.degree(v) < 2) continue;
      const int k = (v + trial) % g.degree(v);
      d[index.offset(v) + k] += 1.0;
      d[index.offset(v) + (k + 1) % g.degree(v)] -= 1.0;
    }
    const double h = 1e-6;
    std::vector<double> plus(p), minus(p);
    for (std::size_t e = 0; e < p.size(); ++e) {
      plus[e] += h * d[e];
      minus[e] -= h * d[e];
    }
    const double numeric = (offlineObjective(g, TransitionMatrix(shared, plus), weights, nullptr) -
                            offlineObjective(g, TransitionMatrix(shared, minus), weights, nullptr)) /
                           (2 * h);
    double analytic = 0.0;
    for (std::size_t e = 0; e < p.size(); ++e) analytic += gradient[e] * d[e];
    EXPECT_NEAR(analytic, numeric, 1e-6 * std::max(1.0, std::fabs(numeric))) << "trial " << trial;
    EXPECT_GT(std::fabs(numeric), 1e-6);  // the direction matters
  }
}

TEST(OfflinePhase, CycleIsExactAlready) {
  const NavigationGraph g = ring8();
  const TransitionOptimizationResult r = optimizeTransitionMatrix(g);
  EXPECT_LT(r.uniform_residual, 1e-12);  // uniform P on a cycle is doubly stochastic
  EXPECT_LT(r.residual, 1e-6);
  EXPECT_TRUE(r.converged);
}

class ExactGrid : public ::testing::TestWithParam<int> {};

TEST_P(ExactGrid, ObstacleFreeGridReachesUniformFrequencies) {
  const int n = GetParam();
  const NavigationGraph g{GridMap(n, n)};
  TransitionOptimizerOptions options;
  options.epsilon = 1e-3;
  const TransitionOptimizationResult r = optimizeTransitionMatrix(g, {}, options);
  EXPECT_GT(r.uniform_residual, 1e-2);  // uniform P favours high-degree cells
  EXPECT_LT(r.residual, 1e-6) << "after " << r.iterations << " iterations";
  EXPECT_TRUE(r.converged);
  expectFeasible(g, r.p, options.epsilon);
  // Cross-check the reported residual with an independent stationary-distribution solve.
  const Eigen::VectorXd lambda = stationaryDistribution(g, r.p);
  EXPECT_NEAR((lambda - Eigen::VectorXd::Constant(n * n, 1.0 / (n * n))).norm(), r.residual, 1e-9);
}

INSTANTIATE_TEST_CASE_P(FourAndSix, ExactGrid, ::testing::Values(4, 6));

TEST(OfflinePhase, OddGridsReachTheBipartiteBound) {
  // A walk alternates the checkerboard classes X (|X| = (n^2+1)/2) and Y, so lambda(X) = 1/2 for every P;
  // the best residual spreads 1/2 evenly inside each class.
  for (int n : {3, 5, 7}) {
    const NavigationGraph g{GridMap(n, n)};
    const double cells = n * n, x = (n * n + 1) / 2, y = n * n / 2;
    const double bound = std::sqrt(x * std::pow(0.5 / x - 1 / cells, 2) + y * std::pow(0.5 / y - 1 / cells, 2));
    const TransitionOptimizationResult r = optimizeTransitionMatrix(g);
    EXPECT_NEAR(r.residual, bound, 1e-6) << n << "x" << n;
    EXPECT_GE(r.residual, bound - 1e-12);
  }
}

TEST(OfflinePhase, DeadEndsFarBetterThanUniform) {
  const NavigationGraph g = deadEnds();
  ASSERT_EQ(g.minDegree(), 1);
  TransitionOptimizerOptions options;
  options.epsilon = 1e-3;
  const TransitionOptimizationResult r = optimizeTransitionMatrix(g, {}, options);
  expectFeasible(g, r.p, options.epsilon);
  EXPECT_GT(r.uniform_residual, 0.05);
  EXPECT_LT(r.residual, r.uniform_residual / 20.0) << r.residual << " vs uniform " << r.uniform_residual;
}

TEST(OfflinePhase, WeightsGiveARegionPriority) {
  // 4x4 grid, the left half weighted 3: its cells must get about 3 times the visit frequency.
  const NavigationGraph g{GridMap(4, 4)};
  std::vector<double> weights(16, 1.0);
  for (int i = 0; i < 16; ++i)
    if (g.map().colOf(g.vertices()[i]) < 2) weights[i] = 3.0;
  const TransitionOptimizationResult r = optimizeTransitionMatrix(g, weights);
  const Eigen::VectorXd lambda = stationaryDistribution(g, r.p);
  EXPECT_LT(r.residual, 1e-3);
  EXPECT_NEAR(lambda(0) / lambda(3), 3.0, 0.05);
  EXPECT_THROW(optimizeTransitionMatrix(g, std::vector<double>(15, 1.0)), std::invalid_argument);
  EXPECT_THROW(optimizeTransitionMatrix(g, std::vector<double>(16, 0.0)), std::invalid_argument);
}

TEST(OfflinePhase, RejectsBadEpsilonAndLargeGraphsForTheGradient) {
  const NavigationGraph g{GridMap(4, 4)};
  TransitionOptimizerOptions options;
  options.epsilon = 0.3;  // 4 * 0.3 > 1
  EXPECT_THROW(optimizeTransitionMatrix(g, {}, options), std::invalid_argument);
  options.epsilon = 1e-3;
  options.max_vertices = 10;  // a limit of the projected gradient only
  EXPECT_NO_THROW(optimizeTransitionMatrix(g, {}, options));
  options.method = OfflinePhaseMethod::kProjectedGradient;
  EXPECT_THROW(optimizeTransitionMatrix(g, {}, options), std::invalid_argument);
}

TEST(TransitionMatrixFile, RoundTripsExactly) {
  const NavigationGraph g = deadEnds();
  const TransitionOptimizationResult r = optimizeTransitionMatrix(g);
  const std::string path = testing_support::testTmpPath("dead_ends.ptm");
  saveTransitionMatrix(r.p, g, path);
  const TransitionMatrix back = loadTransitionMatrix(g, path);
  EXPECT_EQ(back.probabilities(), r.p.probabilities());
}

TEST(TransitionMatrixFile, RejectsOtherMapsAndBrokenFiles) {
  const NavigationGraph g = ring8();
  const std::string path = testing_support::testTmpPath("ring.ptm");
  saveTransitionMatrix(TransitionMatrix::uniform(g), g, path);
  try {
    loadTransitionMatrix(NavigationGraph(GridMap(3, 3)), path);
    FAIL() << "matrix of another map accepted";
  } catch (const FileFormatError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 3);  // "edges 16", the 3x3 free grid has 24
  }
  {
    std::ofstream out(path);
    out << "swarm_coverage-transition-matrix 1\ngrid 3 3\nedges 16\n0 1 0.5\n0 1 0.5\n";
  }
  try {
    loadTransitionMatrix(g, path);
    FAIL() << "repeated edge accepted";
  } catch (const FileFormatError& e) {
    EXPECT_EQ(std::string(e.what()).find(path + ":5: "), 0u) << e.what();
    EXPECT_EQ(e.line(), 5);
  }
  try {
    loadTransitionMatrix(g, testing_support::testTmpPath("missing.ptm"));
    FAIL() << "missing file accepted";
  } catch (const FileFormatError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.file(), testing_support::testTmpPath("missing.ptm"));
  }
}

TEST(PatrolGraphStar, UsesTheGivenMatrixAndRejectsAnotherGraphs) {
  const NavigationGraph g = deadEnds();
  const TransitionOptimizationResult r = optimizeTransitionMatrix(g);
  const PatrolGraphStar pg(g, r.p);
  EXPECT_EQ(pg.transitionMatrix().probabilities(), r.p.probabilities());
  const NavigationGraph other = ring8();
  EXPECT_THROW(PatrolGraphStar(other, r.p), std::invalid_argument);
}

TEST(PatrolGraphStar, OptimisedMatrixDiffersFromEdgeCountingAbove400Cells) {
  // The Moving AI 32x32 maze of issue 16, where the old 400-cell limit made PG* run Edge Counting's walk.
  const std::string file = testing_support::movingAiMap("maze-32-32-2.map");
  ASSERT_FALSE(file.empty());
  const NavigationGraph full(loadMap(file));
  const NavigationGraph g(blockUnreachable(full, {full.vertices().front()}));
  ASSERT_GT(g.vertexCount(), 400);
  const TransitionOptimizationResult r = optimizeTransitionMatrix(g);
  EXPECT_TRUE(r.certified);
  EXPECT_LT(r.residual, r.uniform_residual / 2);
  const std::vector<VertexId> starts(3, g.vertices().front());
  SimulationOptions options;
  options.min_visits = 2;
  const SimulationResult ec = simulateSwarm(EdgeCounting(g), starts, options);
  const SimulationResult uniform = simulateSwarm(PatrolGraphStar(g), starts, options);
  const SimulationResult optimised = simulateSwarm(PatrolGraphStar(g, r.p), starts, options);
  ASSERT_TRUE(ec.complete && optimised.complete);
  EXPECT_EQ(uniform.moves, ec.moves);  // uniform P: Edge Counting's choices (see PatrolGraphStar)
  EXPECT_NE(optimised.paths, ec.paths);
  EXPECT_NE(optimised.moves, ec.moves);
}

}  // namespace
}  // namespace swarm_coverage
