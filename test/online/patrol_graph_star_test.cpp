// PatrolGRAPH*'s online phase (thesis §3.4.2, Algorithm 5) with the uniform P: appendix A (Figs. A.19-A.21).
#include "swarm_coverage/online/patrol_graph_star.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "online/scripted_run.h"

namespace swarm_coverage {
namespace {

using namespace testing_support;  // NOLINT: the scripted-walk helpers of scripted_run.h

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
  VertexId chosen = -1;
  EXPECT_FALSE(wouldChoose(pg, {0, 1, 0, 4, 0, 1}, 0, &chosen));
  EXPECT_TRUE(chosen == 2 || chosen == 5) << chosen;
}

}  // namespace
}  // namespace swarm_coverage
