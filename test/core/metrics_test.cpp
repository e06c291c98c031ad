#include "swarm_coverage/core/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace swarm_coverage {
namespace {

TEST(Metrics, LengthsAreMovesAndStdIsPopulation) {
  // Lengths 2, 4 and 0 moves: max 4, total 6, mean 2, population variance (0 + 4 + 4) / 3.
  const std::vector<Path> paths = {{0, 1, 2}, {0, 1, 2, 1, 0}, {5}};
  const PathMetrics m = computePathMetrics(paths);
  EXPECT_EQ(m.max_length, 4);
  EXPECT_EQ(m.total_length, 6);
  EXPECT_NEAR(m.std_length, std::sqrt(8.0 / 3.0), 1e-12);
  EXPECT_EQ(pathLength({}), 0);
  EXPECT_EQ(computePathMetrics({}).max_length, 0);
}

TEST(TrajectoryLength, AddsTheStepsOfThePolylineAndSkipsHoverNoise) {
  TrajectoryLength flown(0.01);
  EXPECT_EQ(flown.metres(), 0.0);
  flown.add(0.0, 0.0, 1.0);
  EXPECT_EQ(flown.metres(), 0.0);
  flown.add(3.0, 4.0, 1.0);  // 5 m
  EXPECT_NEAR(flown.metres(), 5.0, 1e-12);
  for (int k = 0; k < 100; ++k) flown.add(3.0 + (k % 2) * 0.004, 4.0, 1.0);  // 4 mm jitter: below min_step_m
  EXPECT_NEAR(flown.metres(), 5.0, 1e-12);
  flown.add(3.0, 4.0, 3.0);  // 2 m up
  EXPECT_NEAR(flown.metres(), 7.0, 1e-12);
  // slow motion in steps below min_step_m still counts once it adds up: 100 steps of 5 mm are 0.5 m, less at
  // most min_step_m of the last stretch
  TrajectoryLength slow(0.01);
  for (int k = 0; k <= 100; ++k) slow.add(0.005 * k, 0.0, 0.0);
  EXPECT_GE(slow.metres(), 0.49);
  EXPECT_LE(slow.metres(), 0.5 + 1e-12);
  EXPECT_THROW(flown.add(std::nan(""), 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(TrajectoryLength(-1.0), std::invalid_argument);
}

TEST(Metrics, CoverageCountsEveryVisitIncludingStarts) {
  GridMap map(3, 1);
  map.setBlocked(0, 2, true);
  const NavigationGraph graph(map);
  const std::vector<int> visits = countVisits(graph, {{0, 1, 0}});
  EXPECT_EQ(visits[0], 2);
  EXPECT_EQ(visits[1], 1);
  EXPECT_TRUE(isCoverageComplete(graph, visits, 1));
  EXPECT_FALSE(isCoverageComplete(graph, visits, 2));
  EXPECT_EQ(countUndercovered(graph, visits, 2), 1);
  EXPECT_FALSE(isCoverageComplete(graph, countVisits(graph, {{0}}), 1));
  EXPECT_THROW(countVisits(graph, {{7}}), std::out_of_range);
}

TEST(Metrics, WalkDefectsAreNamed) {
  GridMap map(3, 3);
  map.setBlocked(1, 1, true);
  const NavigationGraph graph(map);
  EXPECT_EQ(describeWalkDefect(graph, {0, 1, 2, 5}), "");
  EXPECT_NE(describeWalkDefect(graph, {}).find("empty"), std::string::npos);
  EXPECT_NE(describeWalkDefect(graph, {0, 2}).find("not an edge"), std::string::npos);
  EXPECT_NE(describeWalkDefect(graph, {1, 4}).find("not a free cell"), std::string::npos);
  EXPECT_NE(describeWalkDefect(graph, {2, 3}).find("not an edge"), std::string::npos);  // row wrap
}

}  // namespace
}  // namespace swarm_coverage
