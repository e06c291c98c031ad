// Edge Counting (thesis §3.3, Algorithm 4): its first iterations on the 4x4 map of appendix A (Fig. A.15).
#include "swarm_coverage/online/edge_counting.h"

#include <gtest/gtest.h>

#include <vector>

#include "online/scripted_run.h"

namespace swarm_coverage {
namespace {

using namespace testing_support;  // NOLINT: the scripted-walk helpers of scripted_run.h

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

}  // namespace
}  // namespace swarm_coverage
