#include "swarm_coverage/offline/replan_mission.h"

#include <gtest/gtest.h>

#include "offline/plan_checker.h"

namespace swarm_coverage {
namespace {

using testing_support::gridFromRows;
using Status = ReplanningMission::Status;

/// A corridor 0-1-2-3-4: robot 0 at 0 covers 1 and 2, robot 1 at 4 covers 3.
class CorridorMission : public testing::Test {
 protected:
  CorridorMission() : graph_(gridFromRows({"....."})), mission_(graph_, {0, 4}, {{0, 1, 2, 1, 0}, {4, 3, 4}}, 3) {}

  void fly(int robot) {
    while (mission_.advance(robot)) {
    }
  }

  NavigationGraph graph_;
  ReplanningMission mission_;
};

TEST_F(CorridorMission, CompletesWhenEveryRobotReportedAndArrived) {
  EXPECT_EQ(mission_.nextVertex(0), 1);
  EXPECT_EQ(mission_.planId(0), 1u);
  EXPECT_FALSE(mission_.replanned(0));
  fly(0);
  EXPECT_FALSE(mission_.done(0));  // arrived, not yet reported
  EXPECT_TRUE(mission_.reportCompleted(0, 1));
  EXPECT_TRUE(mission_.done(0));
  EXPECT_FALSE(mission_.reportCompleted(0, 1));  // a repeat changes nothing
  EXPECT_EQ(mission_.update(), Status::kRunning);
  EXPECT_TRUE(mission_.reportCompleted(1, 1));  // reported before the pose arrived: done once it does
  EXPECT_FALSE(mission_.done(1));
  mission_.advance(1);
  EXPECT_FALSE(mission_.done(1));
  mission_.advance(1);
  EXPECT_TRUE(mission_.done(1));
  EXPECT_EQ(mission_.nextVertex(1), -1);
  EXPECT_FALSE(mission_.advance(1));
  EXPECT_EQ(mission_.update(), Status::kComplete);
  EXPECT_EQ(mission_.flown(0), Path({0, 1, 2, 1, 0}));
  EXPECT_EQ(mission_.flown(1), Path({4, 3, 4}));
  EXPECT_TRUE(mission_.failures().empty());
  EXPECT_EQ(mission_.replans(), 0);
}

// Cell centres of the corridor: vertex c at x = c + 0.5, y = 0.5 [m] (cell size 1).
TEST_F(CorridorMission, SparsePosesReachEveryVertexFlownPastInPlanOrder) {
  EXPECT_FALSE(mission_.observePosition(0, 0.5, 0.5, 0.3));  // at its start: nothing new
  // One pose at 4.5: the flight from 0.5 passed 1 and 2; the plan's next vertex (1 again) lies behind the match
  // of 2, so it is not reached on this segment.
  EXPECT_TRUE(mission_.observePosition(0, 4.5, 0.5, 0.3));
  EXPECT_EQ(mission_.flown(0), Path({0, 1, 2}));
  EXPECT_TRUE(mission_.observePosition(0, 0.5, 0.5, 0.3));  // back home past 1
  EXPECT_EQ(mission_.flown(0), Path({0, 1, 2, 1, 0}));
  EXPECT_FALSE(mission_.observePosition(0, 0.5, 0.5, 0.3));  // end of the plan
  EXPECT_TRUE(mission_.reportCompleted(0, 1));
  EXPECT_TRUE(mission_.done(0));
}

TEST_F(CorridorMission, APoseReachesAVertexOnlyWithinTheTolerance) {
  EXPECT_FALSE(mission_.observePosition(1, 3.5, 0.9, 0.3));  // first pose, 0.4 m beside vertex 3
  EXPECT_EQ(mission_.flown(1), Path({4}));
  EXPECT_TRUE(mission_.observePosition(1, 3.5, 0.7, 0.3));  // the segment comes within 0.2 m
  EXPECT_EQ(mission_.flown(1), Path({4, 3}));
  mission_.fail(1, 1.0, "silent");
  EXPECT_FALSE(mission_.observePosition(1, 4.5, 0.5, 0.3));  // a failed robot reaches nothing
  EXPECT_EQ(mission_.flown(1), Path({4, 3}));
}

TEST_F(CorridorMission, StaleReportsAreIgnored) {
  EXPECT_FALSE(mission_.reportCompleted(0, 2));
  EXPECT_FALSE(mission_.reported(0));
  EXPECT_THROW(mission_.reportCompleted(2, 1), std::out_of_range);
}

TEST_F(CorridorMission, FailureReplansTheUnvisitedCellsAmongSurvivors) {
  mission_.advance(0);  // robot 0 reached 1, then dies; robot 1 has not moved
  const std::vector<int> replanned = mission_.fail(0, 2.5, "silent");
  EXPECT_EQ(replanned, std::vector<int>({1}));
  EXPECT_FALSE(mission_.alive(0));
  ASSERT_EQ(mission_.failures().size(), 1u);
  EXPECT_EQ(mission_.failures()[0].robot, 0);
  EXPECT_DOUBLE_EQ(mission_.failures()[0].time_s, 2.5);
  EXPECT_EQ(mission_.failures()[0].reason, "silent");
  EXPECT_EQ(mission_.replans(), 1);
  EXPECT_EQ(mission_.planId(1), 2u);
  EXPECT_TRUE(mission_.replanned(1));
  // From 4 it must reach 3 and 2 (1 and 0 were flown) and come back: the only shortest such walk.
  EXPECT_EQ(mission_.plan(1), Path({4, 3, 2, 3, 4}));
  EXPECT_FALSE(mission_.reportCompleted(1, 1));  // the old plan's report is stale now
  EXPECT_FALSE(mission_.advance(0));             // a dead robot's poses no longer count
  fly(1);
  EXPECT_TRUE(mission_.reportCompleted(1, 2));
  EXPECT_EQ(mission_.update(), Status::kComplete);
  EXPECT_EQ(mission_.flown(0), Path({0, 1}));
  EXPECT_EQ(mission_.flown(1), Path({4, 3, 2, 3, 4}));
  EXPECT_TRUE(mission_.fail(0, 3.0, "again").empty());  // already failed
  EXPECT_EQ(mission_.failures().size(), 1u);
}

TEST_F(CorridorMission, FailureAfterEverythingWasVisitedNeedsNoReplan) {
  fly(0);
  mission_.reportCompleted(0, 1);
  mission_.advance(1);  // robot 1 reached 3: every cell is on a flown path
  EXPECT_TRUE(mission_.fail(1, 1.0, "silent").empty());
  EXPECT_EQ(mission_.replans(), 0);
  EXPECT_EQ(mission_.update(), Status::kComplete);
}

TEST_F(CorridorMission, NoRobotsLeft) {
  mission_.fail(0, 1.0, "a");
  mission_.fail(1, 1.0, "b");
  EXPECT_EQ(mission_.update(), Status::kNoRobotsLeft);
  EXPECT_FALSE(mission_.missingVertices().empty());
}

TEST_F(CorridorMission, MissedPosesAreReplannedThenTheLimitEndsTheRun) {
  // Robot 0 reports its plan done but was seen only at 1: vertex 2 is replanned (to both robots, from where they
  // were last seen).
  mission_.advance(0);
  mission_.reportCompleted(0, 1);
  EXPECT_FALSE(mission_.done(0));
  EXPECT_TRUE(mission_.acceptCompletion(0));
  EXPECT_FALSE(mission_.acceptCompletion(1));  // robot 1 has not reported
  fly(1);
  mission_.reportCompleted(1, 1);
  std::vector<int> replanned;
  EXPECT_EQ(mission_.update(&replanned), Status::kRunning);
  EXPECT_EQ(replanned, std::vector<int>({0, 1}));
  EXPECT_EQ(mission_.plan(0).front(), 1);  // robot 0 was last seen at 1
  EXPECT_EQ(mission_.plan(0).back(), 0);
  EXPECT_EQ(mission_.plan(1), Path({4}));  // 2 is closer to robot 0's tour: robot 1 just stays home
  fly(0);
  mission_.reportCompleted(0, 2);
  mission_.reportCompleted(1, 2);
  EXPECT_EQ(mission_.update(), Status::kComplete);
}

TEST(ReplanningMission, ReplanLimit) {
  const NavigationGraph graph(gridFromRows({"..."}));
  ReplanningMission mission(graph, {0}, {{0, 1, 2, 1, 0}}, 0);
  mission.reportCompleted(0, 1);
  mission.acceptCompletion(0);
  EXPECT_EQ(mission.update(), Status::kReplanLimit);
}

TEST(ReplanningMission, RejectsBrokenPlans) {
  const NavigationGraph graph(gridFromRows({"..#."}));
  EXPECT_THROW(ReplanningMission(graph, {}, {}, 1), std::invalid_argument);
  EXPECT_THROW(ReplanningMission(graph, {0}, {{0}, {1}}, 1), std::invalid_argument);
  EXPECT_THROW(ReplanningMission(graph, {0}, {{1, 0}}, 1), std::invalid_argument);     // not from its start
  EXPECT_THROW(ReplanningMission(graph, {0}, {{0, 1, 3}}, 1), std::invalid_argument);  // not a walk
  EXPECT_THROW(ReplanningMission(graph, {0}, {{0}}, -1), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
