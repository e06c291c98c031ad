// Node Counting (thesis §3.1, Algorithm 2): its first iterations on the 4x4 map of appendix A (Figs. A.1-A.4).
#include "swarm_coverage/online/node_counting.h"

#include <gtest/gtest.h>

#include <vector>

#include "online/scripted_run.h"

namespace swarm_coverage {
namespace {

using namespace testing_support;  // NOLINT: the scripted-walk helpers of scripted_run.h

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
  // After 0 -> 1: back to the start (count 1) while 2 and 5 have count 0 is not allowed.
  VertexId chosen = -1;
  EXPECT_FALSE(wouldChoose(nc, {0, 1}, 0, &chosen));
  EXPECT_NE(chosen, 0);
}

}  // namespace
}  // namespace swarm_coverage
