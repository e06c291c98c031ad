// The contract of the choose operators (thesis Algorithm 1, Algorithms 2-5): every move goes to a best
// neighbour and the counts add up, ties are broken uniformly, an isolated vertex has no move.
#include "swarm_coverage/online/online_algorithm.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "online/scripted_run.h"
#include "swarm_coverage/online/coverage_agent.h"
#include "swarm_coverage/online/node_counting.h"
#include "swarm_coverage/online/online_algorithm_factory.h"
#include "swarm_coverage/online/patrol_graph_star.h"

namespace swarm_coverage {
namespace {

using testing_support::free4x4;

// ---- invariants under random tie-breaking ----

/// Value the algorithm minimises for edge (v -> w) in `counts` (independent re-statement of Alg. 2-5).
double keyOf(const OnlineCoverageAlgorithm& algorithm, const CountMap& counts, VertexId v, VertexId w) {
  const std::string name = algorithm.name();
  if (name == "nc") return counts.visits(w);
  if (name == "lrta") return counts.lrta(w);
  const int e = counts.edgeIndex().edgeId(v, w);
  if (name == "ec") return counts.edgeCount(e);
  const auto& pg = static_cast<const PatrolGraphStar&>(algorithm);
  return counts.edgeCount(e) / (counts.departures(v) + 1.0) - pg.transitionMatrix().probability(e);
}

class AlgorithmInvariants : public ::testing::TestWithParam<std::string> {};

TEST_P(AlgorithmInvariants, EveryMoveIsToABestNeighbourAndCountsAddUp) {
  GridMap map(5, 4);
  map.setBlocked(1, 2, true);
  map.setBlocked(2, 2, true);
  const NavigationGraph g(map);
  const auto algorithm = makeOnlineAlgorithm(GetParam(), g);
  EXPECT_EQ(algorithm->name(), GetParam());
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    CoverageAgent agent(*algorithm, 0, 1, seed);
    agent.reset({0});
    VertexId v = 0;
    // Invariants for 80 steps, then on until the robot's own map says every cell is visited.
    for (int t = 1; t <= 80 || (!agent.believesCoverageComplete(1) && t <= 5000); ++t) {
      const CountMap before = agent.counts();
      CountUpdate u;
      ASSERT_TRUE(agent.chooseNext(v, &u));
      ASSERT_TRUE(g.adjacent(v, u.to));
      double best = std::numeric_limits<double>::infinity();
      for (VertexId w : g.neighbours(v)) best = std::min(best, keyOf(*algorithm, before, v, w));
      EXPECT_EQ(keyOf(*algorithm, before, v, u.to), best) << GetParam() << " seed " << seed << " t " << t;
      const std::vector<int>& visits = agent.counts().visitCounts();
      int sum = 0;
      for (int c : visits) sum += c;
      EXPECT_EQ(sum, t + 1);
      if (GetParam() == "lrta") {
        EXPECT_EQ(agent.counts().lrta(v), std::max(before.lrta(v), 1 + before.lrta(u.to)));
      }
      if (GetParam() == "ec" || GetParam() == "pg") {
        const int e = g.neighbours(v).size() > 0 ? agent.counts().edgeIndex().edgeId(v, u.to) : -1;
        EXPECT_EQ(agent.counts().edgeCount(e), before.edgeCount(e) + 1);
      }
      v = u.to;
    }
    EXPECT_TRUE(agent.believesCoverageComplete(1)) << GetParam() << " seed " << seed;
  }
}

INSTANTIATE_TEST_CASE_P(AllFour, AlgorithmInvariants, ::testing::Values("nc", "lrta", "ec", "pg"));

TEST(TieBreaking, IsUniformOverTiedNeighbours) {
  const NavigationGraph g = free4x4();
  NodeCounting nc(g);
  CountMap counts = nc.makeCountMap();
  counts.countStarts({5});
  int histogram[16] = {0};
  const int runs = 4000;
  for (int seed = 0; seed < runs; ++seed) {
    RandomTieBreaker ties(robotSeed(99, seed));
    CountUpdate u;
    ASSERT_TRUE(nc.decide(counts, 5, 0, 1, ties, &u));
    ++histogram[u.to];
  }
  for (VertexId w : {1, 4, 6, 9}) EXPECT_NEAR(histogram[w], runs / 4, 160) << w;  // ~ 6 sigma
}

TEST(OnlineCoverageAlgorithm, IsolatedVertexHasNoMove) {
  GridMap map(3, 1);
  map.setBlocked(0, 1, true);
  const NavigationGraph g(map);
  NodeCounting nc(g);
  CoverageAgent a(nc, 0, 1, 1);
  a.reset({0});
  CountUpdate u;
  EXPECT_FALSE(a.chooseNext(0, &u));
}

}  // namespace
}  // namespace swarm_coverage
