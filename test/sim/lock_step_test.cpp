// bullet_sim's lock step with the robots: members, the lag, forgiving late answers, dropping silent robots.
#include "swarm_coverage/sim/lock_step.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace swarm_coverage {
namespace {

TEST(LockStep, ARobotIsWaitedForOnlyAfterItsFirstTarget) {
  LockStep lock(2, 0, 2.0);
  lock.posePublished(0);
  lock.posePublished(0);
  EXPECT_FALSE(lock.member(0));
  EXPECT_FALSE(lock.awaiting(0));  // silent so far (an offline robot before START)
  lock.targetReceived(0, 10.0);    // answers the latest pose: owes nothing
  EXPECT_TRUE(lock.member(0));
  EXPECT_FALSE(lock.awaiting(0));
  lock.posePublished(0);
  EXPECT_TRUE(lock.awaiting(0));
  lock.targetReceived(0, 10.1);
  EXPECT_FALSE(lock.awaiting(0));
  EXPECT_FALSE(lock.member(1));
}

TEST(LockStep, TheLagIsHowManyAnswersAMemberMayOwe) {
  LockStep lock(1, 2, 2.0);
  lock.targetReceived(0, 0.0);
  lock.posePublished(0);
  lock.posePublished(0);
  EXPECT_FALSE(lock.awaiting(0));  // owes 2 = lag
  lock.posePublished(0);
  EXPECT_TRUE(lock.awaiting(0));  // owes 3
  lock.targetReceived(0, 0.1);
  EXPECT_FALSE(lock.awaiting(0));
}

TEST(LockStep, ForgiveLeavesTheLastLagAnswersOwed) {
  LockStep lock(1, 1, 2.0);
  lock.targetReceived(0, 0.0);
  for (int k = 0; k < 5; ++k) lock.posePublished(0);
  lock.forgive();
  EXPECT_FALSE(lock.awaiting(0));  // owes 1 = lag
  lock.posePublished(0);
  EXPECT_TRUE(lock.awaiting(0));
}

TEST(LockStep, ATimeoutForgivesALateRobotAndDropsASilentOne) {
  LockStep lock(3, 0, 2.0);
  lock.targetReceived(0, 9.5);  // late: answered 0.5 s ago
  lock.targetReceived(1, 7.0);  // silent for 3 s
  lock.targetReceived(2, 9.9);  // up to date
  for (int i = 0; i < 3; ++i) lock.posePublished(i);
  lock.targetReceived(2, 9.95);
  const std::vector<LockStep::Late> late = lock.timeOut(10.0);
  ASSERT_EQ(late.size(), 2u);
  EXPECT_EQ(late[0].robot, 0);
  EXPECT_FALSE(late[0].dropped);
  EXPECT_DOUBLE_EQ(late[0].silent_s, 0.5);
  EXPECT_EQ(late[1].robot, 1);
  EXPECT_TRUE(late[1].dropped);
  EXPECT_DOUBLE_EQ(late[1].silent_s, 3.0);
  EXPECT_FALSE(lock.awaiting(0));  // forgiven for this step
  EXPECT_TRUE(lock.member(0));
  EXPECT_FALSE(lock.member(1));  // dropped: the clock runs on without it
  lock.posePublished(0);
  lock.posePublished(1);
  EXPECT_TRUE(lock.awaiting(0));  // waited for again at the next step
  EXPECT_FALSE(lock.awaiting(1));
  lock.targetReceived(1, 12.0);  // back: its target counts for the latest pose
  EXPECT_TRUE(lock.member(1));
  EXPECT_FALSE(lock.awaiting(1));
}

TEST(LockStep, RefusesBadArguments) {
  EXPECT_THROW(LockStep(0, 0, 1.0), std::invalid_argument);
  EXPECT_THROW(LockStep(1, -1, 1.0), std::invalid_argument);
  EXPECT_THROW(LockStep(1, 0, 0.0), std::invalid_argument);
  LockStep lock(1, 0, 1.0);
  EXPECT_THROW(lock.posePublished(1), std::out_of_range);
  EXPECT_THROW(lock.awaiting(-1), std::out_of_range);
}

}  // namespace
}  // namespace swarm_coverage
