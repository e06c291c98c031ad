// CoverageTracker: the coverage monitor's bookkeeping of the robots' walks, on hand-checkable grids.
#include "swarm_coverage/online/coverage_tracker.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace swarm_coverage {
namespace {

// 3x1 corridor: 0 - 1 - 2.
NavigationGraph corridor() { return NavigationGraph(GridMap(3, 1)); }

CountUpdate move(int robot, std::uint32_t seq, VertexId from, VertexId to) {
  CountUpdate u;
  u.robot = robot;
  u.seq = seq;
  u.from = from;
  u.to = to;
  u.visit_increment = 1;
  return u;
}

TEST(CoverageTracker, StartsCountAsVisits) {
  const NavigationGraph g = corridor();
  const CoverageTracker t(g, {0, 2}, 1);
  EXPECT_EQ(t.visits()[0], 1);
  EXPECT_EQ(t.visits()[1], 0);
  EXPECT_EQ(t.visits()[2], 1);
  EXPECT_EQ(t.coveredCount(), 2);
  EXPECT_DOUBLE_EQ(t.coverageFraction(), 2.0 / 3.0);
  EXPECT_FALSE(t.complete());
}

TEST(CoverageTracker, BuildsWalksAndCompletes) {
  const NavigationGraph g = corridor();
  CoverageTracker t(g, {0}, 1);
  EXPECT_EQ(t.add(move(0, 1, 0, 1)), CoverageTracker::Outcome::kApplied);
  EXPECT_FALSE(t.complete());
  EXPECT_EQ(t.add(move(0, 2, 1, 2)), CoverageTracker::Outcome::kApplied);
  EXPECT_TRUE(t.complete());
  EXPECT_EQ(t.paths()[0], (Path{0, 1, 2}));
}

TEST(CoverageTracker, MinVisitsTwoNeedsTwoVisitsEach) {
  const NavigationGraph g = corridor();
  CoverageTracker t(g, {0}, 2);
  t.add(move(0, 1, 0, 1));
  t.add(move(0, 2, 1, 2));
  t.add(move(0, 3, 2, 1));
  EXPECT_EQ(t.coveredCount(), 1);  // only vertex 1 has two visits
  t.add(move(0, 4, 1, 0));
  EXPECT_FALSE(t.complete());  // vertex 2 has one
  t.add(move(0, 5, 0, 1));
  t.add(move(0, 6, 1, 2));
  EXPECT_TRUE(t.complete());
}

TEST(CoverageTracker, DuplicatesAreIgnored) {
  const NavigationGraph g = corridor();
  CoverageTracker t(g, {0}, 1);
  t.add(move(0, 1, 0, 1));
  EXPECT_EQ(t.add(move(0, 1, 0, 1)), CoverageTracker::Outcome::kDuplicate);
  EXPECT_EQ(t.paths()[0], (Path{0, 1}));
  EXPECT_EQ(t.visits()[1], 1);
  EXPECT_EQ(t.duplicateCount(), 1);
}

TEST(CoverageTracker, OutOfOrderUpdatesWaitForTheGap) {
  const NavigationGraph g = corridor();
  CoverageTracker t(g, {0}, 1);
  EXPECT_EQ(t.add(move(0, 2, 1, 2)), CoverageTracker::Outcome::kBuffered);
  EXPECT_EQ(t.bufferedCount(), 1);
  EXPECT_EQ(t.add(move(0, 2, 1, 2)), CoverageTracker::Outcome::kDuplicate);
  EXPECT_EQ(t.paths()[0], (Path{0}));
  EXPECT_EQ(t.add(move(0, 1, 0, 1)), CoverageTracker::Outcome::kApplied);
  EXPECT_EQ(t.paths()[0], (Path{0, 1, 2}));
  EXPECT_EQ(t.bufferedCount(), 0);
  EXPECT_TRUE(t.complete());
}

TEST(CoverageTracker, RejectsUpdatesThatBreakTheWalk) {
  const NavigationGraph g = corridor();
  CoverageTracker t(g, {0, 0}, 1);
  std::string why;
  EXPECT_EQ(t.add(move(0, 1, 1, 2), &why), CoverageTracker::Outcome::kRejected);  // robot 0 is at 0, not 1
  EXPECT_NE(why.find("at 0"), std::string::npos) << why;
  EXPECT_EQ(t.add(move(1, 1, 0, 2), &why), CoverageTracker::Outcome::kRejected);  // 0 and 2 are not adjacent
  EXPECT_EQ(t.add(move(2, 1, 0, 1), &why), CoverageTracker::Outcome::kRejected);  // no robot 2
  EXPECT_EQ(t.add(move(0, 0, 0, 1), &why), CoverageTracker::Outcome::kRejected);  // seq 0
  EXPECT_EQ(t.rejectedCount(), 4);
  EXPECT_EQ(t.paths()[0], (Path{0}));
  EXPECT_EQ(t.paths()[1], (Path{0}));
  // The rejected seq is consumed; the next update continues the walk.
  EXPECT_EQ(t.add(move(0, 2, 0, 1)), CoverageTracker::Outcome::kApplied);
  EXPECT_EQ(t.paths()[0], (Path{0, 1}));
}

TEST(CoverageTracker, RefusesBadSetup) {
  GridMap map(2, 1);
  map.setBlocked(1, true);
  const NavigationGraph g(map);
  EXPECT_THROW(CoverageTracker(g, {1}, 1), std::invalid_argument);
  EXPECT_THROW(CoverageTracker(g, {}, 1), std::invalid_argument);
  EXPECT_THROW(CoverageTracker(g, {0}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
