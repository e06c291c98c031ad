// First iterations of the four online algorithms on the obstacle-free 4x4 map (thesis appendix A) and
// the invariants of their choose operators (thesis Algorithms 2-5).
#include "swarm_coverage/online/online_algorithm.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace swarm_coverage {
namespace {

/// Chooses, at each tie, the vertex the test scripted next; records whether the script was allowed.
class ScriptedTieBreaker : public TieBreaker {
 public:
  VertexId wanted = -1;
  bool wanted_was_candidate = true;
  int pick(const VertexId* candidates, int n) override {
    for (int i = 0; i < n; ++i)
      if (candidates[i] == wanted) return i;
    wanted_was_candidate = false;
    return 0;
  }
};

using CountGrid = std::vector<int>;  // 16 entries, row-major

NavigationGraph free4x4() { return NavigationGraph(GridMap(4, 4)); }

/// Drives one robot along `script` (script[0] = start) and returns the visit map at each t in `times`,
/// failing if the algorithm could not have chosen a scripted vertex.
struct ScriptedRun {
  std::vector<CountGrid> visits;
  std::vector<CountGrid> lrta;
};

ScriptedRun runScript(const OnlineCoverageAlgorithm& algorithm, const std::vector<VertexId>& script,
                      const std::vector<int>& times) {
  CountMap counts = algorithm.makeCountMap();
  counts.countStarts({script[0]});
  ScriptedTieBreaker ties;
  ScriptedRun run;
  auto snapshot = [&](int t) {
    if (std::find(times.begin(), times.end(), t) == times.end()) return;
    run.visits.push_back(counts.visitCounts());
    if (counts.fields().lrta) run.lrta.push_back(counts.lrtaValues());
  };
  snapshot(0);
  for (std::size_t t = 1; t < script.size(); ++t) {
    ties.wanted = script[t];
    CountUpdate u;
    EXPECT_TRUE(algorithm.decide(counts, script[t - 1], 0, static_cast<std::uint32_t>(t), ties, &u));
    EXPECT_TRUE(ties.wanted_was_candidate)
        << algorithm.name() << ": step " << t << " to " << script[t] << " is not a best choice";
    EXPECT_EQ(u.to, script[t]) << algorithm.name() << ": step " << t;
    EXPECT_EQ(u.from, script[t - 1]);
    EXPECT_EQ(u.seq, t);
    counts.apply(u);
    snapshot(static_cast<int>(t));
  }
  return run;
}

// ---- Appendix A, count maps transcribed from the thesis ----

TEST(AppendixA, NodeCountingReproducesFiguresA1ToA4) {
  const NavigationGraph g = free4x4();
  NodeCounting nc(g);
  // The trajectory the figures show: 0 1 2 6 | 10 9 8 | 12 13 14.
  const ScriptedRun run = runScript(nc, {0, 1, 2, 6, 10, 9, 8, 12, 13, 14}, {0, 3, 6, 9});
  ASSERT_EQ(run.visits.size(), 4u);
  const CountGrid a1 = {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const CountGrid a2 = {1, 1, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const CountGrid a3 = {1, 1, 1, 0, 0, 0, 1, 0, 1, 1, 1, 0, 0, 0, 0, 0};
  const CountGrid a4 = {1, 1, 1, 0, 0, 0, 1, 0, 1, 1, 1, 0, 1, 1, 1, 0};
  EXPECT_EQ(run.visits[0], a1);
  EXPECT_EQ(run.visits[1], a2);
  EXPECT_EQ(run.visits[2], a3);
  EXPECT_EQ(run.visits[3], a4);
}

TEST(AppendixA, NodeCountingRejectsANonMinimalMove) {
  const NavigationGraph g = free4x4();
  NodeCounting nc(g);
  CountMap counts = nc.makeCountMap();
  counts.countStarts({0});
  ScriptedTieBreaker ties;
  CountUpdate u;
  ties.wanted = 1;
  ASSERT_TRUE(nc.decide(counts, 0, 0, 1, ties, &u));
  counts.apply(u);
  ties.wanted = 0;  // back to the start (count 1) while 2 and 5 have count 0: not allowed
  ASSERT_TRUE(nc.decide(counts, 1, 0, 2, ties, &u));
  EXPECT_FALSE(ties.wanted_was_candidate);
  EXPECT_NE(u.to, 0);
}

TEST(AppendixA, LrtaReproducesVisitMapAndLrtaMaps) {
  const NavigationGraph g = free4x4();
  Lrta lrta(g);
  const ScriptedRun run = runScript(lrta, {0, 1, 2, 6}, {0, 3});
  ASSERT_EQ(run.visits.size(), 2u);
  // Fig. A.10: the LRTA-count map at t = 0 is all zeros; the surviving visit map of Fig. A.5-A.9 is t = 3.
  EXPECT_EQ(run.lrta[0], CountGrid(16, 0));
  const CountGrid visits_t3 = {1, 1, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(run.visits[1], visits_t3);
  // Algorithm 3 by hand: each left vertex gets 1 + c_LRTA(chosen neighbour) = 1 + 0.
  const CountGrid lrta_t3 = {1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(run.lrta[1], lrta_t3);
}

TEST(AppendixA, LrtaLearnsDistancesToUnvisitedCells) {
  // On a 1x4 corridor 0-1-2-3, a robot at 0 walks to 3 and back; by hand: after 0->1->2->3, c = 1,1,1,0;
  // at 3 the only neighbour is 2: c(3) = 2; at 2: neighbours 1 (1) and 3 (2): go to 1, c(2) = 2.
  const NavigationGraph g{GridMap(4, 1)};
  Lrta lrta(g);
  const ScriptedRun run = runScript(lrta, {0, 1, 2, 3, 2, 1}, {5});
  const CountGrid expected = {1, 1, 2, 2};
  EXPECT_EQ(run.lrta[0], expected);
}

TEST(AppendixA, EdgeCountingStartsLikeFigureA15) {
  const NavigationGraph g = free4x4();
  EdgeCounting ec(g);
  const ScriptedRun run = runScript(ec, {0, 1, 0, 4}, {0, 3});
  const CountGrid a15 = {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(run.visits[0], a15);
  // By hand: at 0 the edge 0->1 was used once, so the second departure must take 0->4.
  const CountGrid t3 = {2, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(run.visits[1], t3);
}

TEST(AppendixA, PatrolGraphStarUniformReproducesFiguresA19ToA21) {
  const NavigationGraph g = free4x4();
  PatrolGraphStar pg(g);
  const ScriptedRun run = runScript(pg, {0, 1, 0, 4, 0, 1, 5}, {0, 3, 6});
  ASSERT_EQ(run.visits.size(), 3u);
  const CountGrid a19 = {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const CountGrid a20 = {2, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const CountGrid a21 = {3, 2, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(run.visits[0], a19);
  EXPECT_EQ(run.visits[1], a20);
  EXPECT_EQ(run.visits[2], a21);
}

TEST(AppendixA, PatrolGraphStarRefusesToRepeatAnOverservedEdge) {
  // At 1 after 0->1->0->4->0->1: c(1) = 2 with k(1,0) = 1: Delta p = 1/2 - 1/3 > -1/3, so 1->0 is not best.
  const NavigationGraph g = free4x4();
  PatrolGraphStar pg(g);
  CountMap counts = pg.makeCountMap();
  counts.countStarts({0});
  ScriptedTieBreaker ties;
  const std::vector<VertexId> script = {0, 1, 0, 4, 0, 1};
  CountUpdate u;
  for (std::size_t t = 1; t < script.size(); ++t) {
    ties.wanted = script[t];
    ASSERT_TRUE(pg.decide(counts, script[t - 1], 0, static_cast<std::uint32_t>(t), ties, &u));
    counts.apply(u);
  }
  ties.wanted = 0;
  ties.wanted_was_candidate = true;
  ASSERT_TRUE(pg.decide(counts, 1, 0, 6, ties, &u));
  EXPECT_FALSE(ties.wanted_was_candidate);
  EXPECT_TRUE(u.to == 2 || u.to == 5);
}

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

TEST(Factory, KnowsTheFourNamesAndRejectsOthers) {
  const NavigationGraph g = free4x4();
  for (const std::string& name : onlineAlgorithmNames()) EXPECT_EQ(makeOnlineAlgorithm(name, g)->name(), name);
  EXPECT_THROW(makeOnlineAlgorithm("astar", g), std::invalid_argument);
}

TEST(CoverageAgent, IgnoresItsOwnEchoAndDuplicates) {
  const NavigationGraph g = free4x4();
  NodeCounting nc(g);
  CoverageAgent a(nc, 0, 2, 1), b(nc, 1, 2, 2);
  a.reset({0, 15});
  b.reset({0, 15});
  CountUpdate u;
  ASSERT_TRUE(a.chooseNext(0, &u));
  EXPECT_EQ(a.counts().visits(u.to), 1);
  EXPECT_FALSE(a.receive(u));  // echo
  EXPECT_TRUE(b.receive(u));
  EXPECT_FALSE(b.receive(u));  // duplicate
  EXPECT_EQ(a.counts().visitCounts(), b.counts().visitCounts());
  EXPECT_THROW(a.chooseNext(-1, &u), std::invalid_argument);
  EXPECT_THROW(CoverageAgent(nc, 2, 2, 1), std::invalid_argument);
}

TEST(CoverageAgent, ResetRestartsTheSameRun) {
  const NavigationGraph g = free4x4();
  Lrta lrta(g);
  CoverageAgent agent(lrta, 0, 1, 77);
  std::vector<VertexId> first, second;
  for (std::vector<VertexId>* walk : {&first, &second}) {
    agent.reset({0});
    VertexId v = 0;
    for (int t = 0; t < 30; ++t) {
      CountUpdate u;
      ASSERT_TRUE(agent.chooseNext(v, &u));
      EXPECT_EQ(u.seq, static_cast<std::uint32_t>(t + 1));
      v = u.to;
      walk->push_back(v);
    }
  }
  EXPECT_EQ(first, second);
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
