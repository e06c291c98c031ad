// One robot's side of the online protocol: echoes, duplicates, reset.
#include "swarm_coverage/online/coverage_agent.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "online/scripted_run.h"
#include "swarm_coverage/online/lrta.h"
#include "swarm_coverage/online/node_counting.h"

namespace swarm_coverage {
namespace {

using testing_support::free4x4;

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

}  // namespace
}  // namespace swarm_coverage
