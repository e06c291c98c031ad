// sim_clock's leash on the robots' heartbeats (issue 11 item 4): the clock waits for a starved robot, and lets a
// dead one go after its wall-clock limit.
#include "swarm_coverage/sim/clock_leash.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace swarm_coverage {
namespace {

TEST(ClockLeash, TheClockLeadsTheSlowestRobotByAtMostMaxLead) {
  ClockLeash leash(3, 2.0, 3.0);
  leash.start(1.0, 0.0);
  EXPECT_DOUBLE_EQ(leash.limit(0.1), 3.0);
  leash.heard(0, 2.5, 0.2);
  leash.heard(1, 2.8, 0.2);  // robot 2 is still at 1.0
  EXPECT_DOUBLE_EQ(leash.limit(0.3), 3.0);
  EXPECT_EQ(leash.slowest(), 2);
  leash.heard(2, 2.0, 0.4);
  EXPECT_DOUBLE_EQ(leash.limit(0.5), 4.0);  // robot 2 at 2.0 is the slowest now
  EXPECT_EQ(leash.slowest(), 2);
}

TEST(ClockLeash, StampsNeverGoBack) {
  ClockLeash leash(1, 1.0, 3.0);
  leash.start(0.0, 0.0);
  leash.heard(0, 5.0, 0.1);
  leash.heard(0, 4.0, 0.2);  // out of order
  EXPECT_DOUBLE_EQ(leash.limit(0.3), 6.0);
}

TEST(ClockLeash, ASilentRobotIsLetGoAfterDropAfterAndHoldsAgainWhenHeard) {
  ClockLeash leash(2, 2.0, 3.0);
  leash.start(1.0, 0.0);
  leash.heard(0, 2.0, 1.0);
  EXPECT_DOUBLE_EQ(leash.limit(3.0), 3.0);  // robot 1 (at 1.0) silent 3 s: not yet dropped
  EXPECT_TRUE(leash.newlyDropped().empty());
  leash.heard(0, 2.5, 3.05);
  EXPECT_DOUBLE_EQ(leash.limit(3.1), 4.5);  // robot 1 dropped: robot 0 alone holds
  EXPECT_EQ(leash.newlyDropped(), std::vector<int>({1}));
  EXPECT_FALSE(leash.holds(1));
  EXPECT_DOUBLE_EQ(leash.limit(3.2), 4.5);
  EXPECT_TRUE(leash.newlyDropped().empty());  // reported once
  leash.heard(1, 4.0, 3.3);                   // it answers again
  EXPECT_TRUE(leash.holds(1));
  EXPECT_DOUBLE_EQ(leash.limit(3.4), 4.5);
}

TEST(ClockLeash, NoRobotHoldingMeansNoLimit) {
  ClockLeash leash(1, 2.0, 1.0);
  leash.start(1.0, 0.0);
  EXPECT_TRUE(std::isinf(leash.limit(5.0)));
  EXPECT_EQ(leash.slowest(), -1);
}

TEST(ClockLeash, RejectsBadArguments) {
  EXPECT_THROW(ClockLeash(0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(ClockLeash(1, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(ClockLeash(1, 1.0, 0.0), std::invalid_argument);
  ClockLeash leash(1, 1.0, 1.0);
  EXPECT_THROW(leash.heard(1, 0.0, 0.0), std::out_of_range);
}

}  // namespace
}  // namespace swarm_coverage
