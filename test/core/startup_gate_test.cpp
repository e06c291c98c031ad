// The startup gate of a run (issue 11 item 1): opens when every robot announced itself, times out otherwise.
#include "swarm_coverage/core/startup_gate.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace swarm_coverage {
namespace {

TEST(StartupGate, OpensOnlyWhenEveryRobotHasAnnouncedItself) {
  StartupGate gate(3, 10.0, 100.0);
  EXPECT_EQ(gate.poll(100.0), StartupGate::State::kWaiting);
  gate.announce(2);
  gate.announce(0);
  gate.announce(2);  // a repeat counts once
  EXPECT_EQ(gate.readyCount(), 2);
  EXPECT_EQ(gate.poll(105.0), StartupGate::State::kWaiting);
  EXPECT_EQ(gate.missing(), std::vector<int>({1}));
  gate.announce(1);
  EXPECT_EQ(gate.poll(106.0), StartupGate::State::kOpen);
  EXPECT_TRUE(gate.missing().empty());
}

TEST(StartupGate, TimesOutNamingTheRobotsThatNeverCameUp) {
  StartupGate gate(4, 10.0, 100.0);
  gate.announce(1);
  gate.announce(3);
  EXPECT_EQ(gate.poll(110.0), StartupGate::State::kWaiting);  // exactly the limit: still waiting
  EXPECT_EQ(gate.poll(110.5), StartupGate::State::kTimedOut);
  EXPECT_EQ(gate.missing(), std::vector<int>({0, 2}));
}

TEST(StartupGate, TellsRobotsThatAreUpButNotReadyFromThoseNeverHeard) {
  StartupGate gate(3, 1.0, 0.0);
  gate.hear(0);      // up, waiting for its peers
  gate.announce(1);  // ready (and so heard)
  EXPECT_EQ(gate.poll(0.5), StartupGate::State::kWaiting);
  EXPECT_EQ(gate.missing(), std::vector<int>({0, 2}));
  EXPECT_EQ(gate.unheard(), std::vector<int>({2}));
  EXPECT_EQ(gate.poll(2.0), StartupGate::State::kTimedOut);
  gate.hear(2);  // too late
  EXPECT_EQ(gate.unheard(), std::vector<int>({2}));
}

TEST(StartupGate, OpenAndTimedOutAreFinal) {
  StartupGate open(1, 1.0, 0.0);
  open.announce(0);
  EXPECT_EQ(open.poll(0.5), StartupGate::State::kOpen);
  EXPECT_EQ(open.poll(50.0), StartupGate::State::kOpen);  // no timeout after opening

  StartupGate late(2, 1.0, 0.0);
  late.announce(0);
  EXPECT_EQ(late.poll(2.0), StartupGate::State::kTimedOut);
  late.announce(1);  // too late: the run has ended
  EXPECT_EQ(late.poll(2.1), StartupGate::State::kTimedOut);
  EXPECT_EQ(late.missing(), std::vector<int>({1}));
}

TEST(StartupGate, RejectsBadArguments) {
  EXPECT_THROW(StartupGate(0, 1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(StartupGate(2, 0.0, 0.0), std::invalid_argument);
  StartupGate gate(2, 1.0, 0.0);
  EXPECT_THROW(gate.announce(2), std::out_of_range);
  EXPECT_THROW(gate.announce(-1), std::out_of_range);
  EXPECT_THROW(gate.hear(2), std::out_of_range);
}

}  // namespace
}  // namespace swarm_coverage
