// PatrolGRAPH*'s online phase (thesis §3.4.2, Algorithm 5) with the uniform P: appendix A (Figs. A.19-A.21).
#include "swarm_coverage/online/patrol_graph_star.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "online/scripted_run.h"

namespace swarm_coverage {
namespace {

using testing_support::CountGrid;
using testing_support::free4x4;
using testing_support::runScript;
using testing_support::ScriptedRun;
using testing_support::ScriptedTieBreaker;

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

}  // namespace
}  // namespace swarm_coverage
