// Failure detection on the robots' own heartbeats (issue 11 item 4): a live robot is never declared failed
// however late its heartbeats are delivered or however long the detector itself stalls; a silent one is.
#include "swarm_coverage/core/failure_detector.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace swarm_coverage {
namespace {

FailureDetectorParams fiveSecondsOneWall() {
  FailureDetectorParams p;
  p.timeout_s = 5.0;
  p.min_wall_silence_s = 1.0;
  p.max_credited_gap_s = 0.25;
  return p;
}

TEST(FailureDetector, NobodyIsJudgedBeforeTheRunStarts) {
  FailureDetector detector(2, fiveSecondsOneWall());
  EXPECT_TRUE(detector.check(100.0, 100.0).empty());
  EXPECT_FALSE(detector.started());
}

TEST(FailureDetector, ALiveRobotIsNeverFailedAndASilentOneIs) {
  // 20x real time: 1 s of ROS time per 0.05 s of wall time; robot 0 beats every second, robot 1 dies at t = 10.
  FailureDetector detector(2, fiveSecondsOneWall());
  detector.start(1.0, 0.0);
  std::vector<int> failed;
  double failed_at = -1.0;
  std::uint32_t seq0 = 0, seq1 = 0;
  for (int step = 1; step <= 400; ++step) {  // checks every 0.05 s wall = 1 s of ROS time
    const double now = 1.0 + step, wall = 0.05 * step;
    detector.heard(0, ++seq0, now, now, wall);
    if (now <= 10.0) detector.heard(1, ++seq1, now, now, wall);
    for (int r : detector.check(now, wall)) {
      failed.push_back(r);
      failed_at = now;
    }
  }
  EXPECT_EQ(failed, std::vector<int>({1}));
  // ROS silence > 5 s is reached at t = 16, but the wall rule needs > 1 s of listening: 21 checks of 0.05 s.
  EXPECT_GT(failed_at, 16.0);
  EXPECT_LE(failed_at, 10.0 + 22.0);
  EXPECT_TRUE(detector.watched(0));
  EXPECT_FALSE(detector.watched(1));
}

TEST(FailureDetector, TheRobotsSendStampCountsNotTheDeliveryTime) {
  FailureDetector detector(1, fiveSecondsOneWall());
  detector.start(0.0, 0.0);
  // heartbeats sent at 1..9 s reach the detector only at t = 9.5 (a congested network): the robot was alive
  for (std::uint32_t s = 1; s <= 9; ++s) detector.heard(0, s, s, 9.5, 3.0);
  EXPECT_DOUBLE_EQ(detector.silence(0, 9.5), 0.5);
  EXPECT_TRUE(detector.check(9.5, 3.0).empty());
  EXPECT_EQ(detector.statistics(0).heard, 9);
  EXPECT_EQ(detector.statistics(0).missed, 0);
}

TEST(FailureDetector, ItsOwnStallIsNotTheRobotsSilence) {
  FailureDetector detector(1, fiveSecondsOneWall());
  detector.start(0.0, 0.0);
  detector.heard(0, 1, 1.0, 1.0, 0.1);
  // the detector gets no CPU for 10 s of wall time while the clock runs 60 s on: one check credits 0.25 s only
  EXPECT_TRUE(detector.check(61.0, 10.1).empty());
  EXPECT_NEAR(detector.wallSilence(0), 0.25, 1e-12);
  // the robot's heartbeats, queued meanwhile, are processed next: it is alive
  detector.heard(0, 2, 60.5, 61.0, 10.11);
  EXPECT_TRUE(detector.check(61.0, 10.2).empty());
  // ... and if nothing comes, 1 s of real listening later it is failed
  std::vector<int> failed;
  for (int k = 1; k <= 30 && failed.empty(); ++k) failed = detector.check(61.0 + k, 10.2 + 0.05 * k);
  EXPECT_EQ(failed, std::vector<int>({0}));
}

TEST(FailureDetector, StampsAheadOrUnknownCountAsReceiptTime) {
  FailureDetector detector(1, fiveSecondsOneWall());
  detector.start(0.0, 0.0);
  detector.heard(0, 1, 1e9, 2.0, 0.1);  // a robot on another clock: never "alive forever"
  EXPECT_DOUBLE_EQ(detector.silence(0, 2.0), 0.0);
  EXPECT_DOUBLE_EQ(detector.silence(0, 9.0), 7.0);
  detector.heard(0, 2, 0.0, 8.0, 0.2);  // no clock yet at the robot: taken as received now
  EXPECT_DOUBLE_EQ(detector.silence(0, 9.0), 1.0);
}

TEST(FailureDetector, CountsMissedAndStaleHeartbeatsAndAcceptsARestart) {
  FailureDetector detector(1, fiveSecondsOneWall());
  detector.start(0.0, 0.0);
  detector.heard(0, 1, 1.0, 1.0, 0.0);
  detector.heard(0, 4, 4.0, 4.0, 0.0);  // 2 and 3 lost
  detector.heard(0, 3, 3.0, 4.0, 0.0);  // late: stale
  detector.heard(0, 4, 4.0, 4.0, 0.0);  // repeated: stale
  EXPECT_EQ(detector.statistics(0).missed, 2);
  EXPECT_EQ(detector.statistics(0).stale, 2);
  detector.heard(0, 1, 5.0, 5.0, 0.0);  // the node restarted
  EXPECT_EQ(detector.statistics(0).heard, 3);
  EXPECT_DOUBLE_EQ(detector.silence(0, 5.0), 0.0);
  EXPECT_EQ(detector.missedTotal(), 2);
}

TEST(FailureDetector, ARemovedRobotIsNeverReported) {
  FailureDetector detector(2, fiveSecondsOneWall());
  detector.start(0.0, 0.0);
  detector.remove(1);
  std::vector<int> failed;
  for (int k = 1; k <= 100; ++k)
    for (int r : detector.check(k, 0.05 * k)) failed.push_back(r);
  EXPECT_EQ(failed, std::vector<int>({0}));
}

TEST(FailureDetector, ARobotNotJudgedWhileDoneIsJudgedAgainWhenItGetsWork) {
  // robots 0 and 1 finish their plans at t = 10 and are not judged; robot 1 dies at t = 12 (robot 0 keeps beating);
  // at t = 40 a replan gives both work again: robot 1 is failed at the next check, robot 0 never
  FailureDetector detector(2, fiveSecondsOneWall());
  detector.start(0.0, 0.0);
  std::vector<int> failed;
  std::uint32_t seq0 = 0, seq1 = 0;
  for (int k = 1; k <= 60; ++k) {
    const double now = k, wall = 0.05 * k;
    detector.heard(0, ++seq0, now, now, wall);
    if (now <= 12.0) detector.heard(1, ++seq1, now, now, wall);
    const bool has_work = now <= 10.0 || now >= 40.0;
    detector.setJudged(0, has_work);
    detector.setJudged(1, has_work);
    for (int r : detector.check(now, wall)) failed.push_back(r);
    if (now < 40.0) {
      EXPECT_TRUE(failed.empty()) << "at t = " << now;
    }
    EXPECT_TRUE(detector.watched(0));
  }
  EXPECT_EQ(failed, std::vector<int>({1}));
  EXPECT_FALSE(detector.watched(1));
  EXPECT_TRUE(detector.judged(0));
}

TEST(FailureDetector, KeepsTheStampsOfEveryRobotWatchedOrNot) {
  FailureDetector detector(2, fiveSecondsOneWall());
  EXPECT_FALSE(detector.heardWithin(0, 0.0, 5.0));  // none came yet
  detector.start(0.0, 0.0);
  EXPECT_FALSE(detector.heardWithin(0, 0.0, 5.0));  // the start is no heartbeat
  detector.remove(1);
  detector.heard(1, 1, 20.0, 20.5, 1.0);  // a removed robot that still beats
  EXPECT_TRUE(detector.heardWithin(1, 24.0, 5.0));
  EXPECT_FALSE(detector.heardWithin(1, 25.5, 5.0));
  EXPECT_TRUE(detector.check(30.0, 1.5).empty());  // robot 1 removed; robot 0 only 0.25 s of listening
  EXPECT_FALSE(detector.watched(1));
}

TEST(FailureDetector, RejectsBadArguments) {
  EXPECT_THROW(FailureDetector(0, FailureDetectorParams()), std::invalid_argument);
  FailureDetectorParams zero;
  zero.timeout_s = 0.0;
  EXPECT_THROW(FailureDetector(1, zero), std::invalid_argument);
  FailureDetectorParams no_gap;
  no_gap.max_credited_gap_s = 0.0;
  EXPECT_THROW(FailureDetector(1, no_gap), std::invalid_argument);
  FailureDetector detector(1, FailureDetectorParams());
  EXPECT_THROW(detector.heard(1, 1, 0.0, 0.0, 0.0), std::out_of_range);
}

}  // namespace
}  // namespace swarm_coverage
