// LRTA* for coverage (thesis §3.2, Algorithm 3): appendix A (Figs. A.5-A.10) and learnt values by hand.
#include "swarm_coverage/online/lrta.h"

#include <gtest/gtest.h>

#include <vector>

#include "online/scripted_run.h"

namespace swarm_coverage {
namespace {

using namespace testing_support;  // NOLINT: the scripted-walk helpers of scripted_run.h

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

}  // namespace
}  // namespace swarm_coverage
