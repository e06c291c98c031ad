// The monitor's bookkeeping and the ROS-free helpers of the node layer, on hand-checkable grids.
#include "swarm_coverage/ros/coverage_tracker.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "swarm_coverage/ros/kinematic_vehicle_node.h"
#include "swarm_coverage/ros/node_params.h"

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

TEST(OnlineLowerBound, CountsVisitsAndDistances) {
  // 5x1 corridor 0..4, c = 1. One robot at 0: max(ceil((5-1)/1), d(0,4) = 4) = 4.
  const NavigationGraph line(GridMap(5, 1));
  EXPECT_EQ(onlineLowerBound(line, {0}, 1), 4);
  // Two robots at 0: visits give ceil((5-2)/2) = 2, distance gives 4.
  EXPECT_EQ(onlineLowerBound(line, {0, 0}, 1), 4);
  // Robots at 0 and 4: visits ceil(3/2) = 2, distance max_v min_i d = 2 (vertex 2).
  EXPECT_EQ(onlineLowerBound(line, {0, 4}, 1), 2);
  // c = 3, robots at 0 and 4: ceil((15 - 2)/2) = 7.
  EXPECT_EQ(onlineLowerBound(line, {0, 4}, 3), 7);
}

TEST(OnlineLowerBound, FreeSquare) {
  // 3x3 free, one robot in the centre (4): visits ceil(8/1) = 8 > distance 2.
  const NavigationGraph square(GridMap(3, 3));
  EXPECT_EQ(onlineLowerBound(square, {4}, 1), 8);
  // Nine robots on all cells: 0.
  EXPECT_EQ(onlineLowerBound(square, {0, 1, 2, 3, 4, 5, 6, 7, 8}, 1), 0);
}

TEST(NodeParameters, VertexLists) {
  EXPECT_EQ(parseVertexList("starts", ""), std::vector<VertexId>{});
  EXPECT_EQ(parseVertexList("starts", "3"), std::vector<VertexId>{3});
  EXPECT_EQ(parseVertexList("starts", "0, 5,17"), (std::vector<VertexId>{0, 5, 17}));
  EXPECT_THROW(parseVertexList("starts", "1,,2"), ParameterError);
  EXPECT_THROW(parseVertexList("starts", "1,-2"), ParameterError);
  EXPECT_THROW(parseVertexList("starts", "1,2,"), ParameterError);
  EXPECT_THROW(parseVertexList("starts", "a"), ParameterError);
}

TEST(NodeParameters, StartsResolution) {
  GridMap map(3, 1);
  map.setBlocked(0, true);
  const NavigationGraph g(map);
  EXPECT_EQ(resolveStarts(g, "", 2), (std::vector<VertexId>{1, 1}));  // first free cell for all
  EXPECT_EQ(resolveStarts(g, "2", 3), (std::vector<VertexId>{2, 2, 2}));
  EXPECT_EQ(resolveStarts(g, "2,1", 2), (std::vector<VertexId>{2, 1}));
  EXPECT_THROW(resolveStarts(g, "1,2", 3), ParameterError);
  try {
    resolveStarts(g, "0", 1);
    FAIL() << "a start on an obstacle was accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("obstacle"), std::string::npos) << e.what();
  }
  EXPECT_THROW(resolveStarts(g, "3", 1), ParameterError);
}

TEST(NodeParameters, ControlModesAndPositionalArguments) {
  EXPECT_EQ(parseControlMode("sim"), ControlMode::kSim);
  EXPECT_EQ(parseControlMode("field"), ControlMode::kField);
  EXPECT_THROW(parseControlMode("bullet"), ParameterError);
  char arg0[] = "quadNodeCount", arg1[] = "0", arg2[] = "__name:=quad_0", arg3[] = "map.txt";
  char* argv[] = {arg0, arg1, arg2, arg3};
  EXPECT_EQ(positionalArguments(4, argv), (std::vector<std::string>{"0", "map.txt"}));
}

TEST(NodeParameters, MapErrorsNameTheFile) {
  try {
    loadMapParameter("/nonexistent/map.txt");
    FAIL() << "a missing map was accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/map.txt"), std::string::npos) << e.what();
  }
}

TEST(KinematicVehicle, FliesStraightAtItsSpeedAndStops) {
  KinematicVehicle v(Eigen::Vector3d(0, 0, 0), 2.0);
  v.setTarget(Eigen::Vector3d(3, 4, 0));  // 5 m away
  v.update(1.0);
  EXPECT_NEAR(v.position().x(), 1.2, 1e-12);
  EXPECT_NEAR(v.position().y(), 1.6, 1e-12);
  v.update(0.0);
  v.update(-1.0);
  EXPECT_NEAR(v.position().norm(), 2.0, 1e-12);
  v.update(10.0);  // would overshoot: stops on the target
  EXPECT_EQ(v.position(), Eigen::Vector3d(3, 4, 0));
  EXPECT_THROW(KinematicVehicle(Eigen::Vector3d::Zero(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
