#include "swarm_coverage/offline/replan.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "offline/plan_checker.h"
#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/offline/coverage_planner.h"

namespace swarm_coverage {
namespace {

using testing_support::gridFromRows;

/// Every walk is a walk of the graph from robot i's current vertex (to its home with return_home), and every
/// target lies on some walk.
testing::AssertionResult isValidReplan(const NavigationGraph& graph, const std::vector<ReplanRobot>& robots,
                                       const std::vector<VertexId>& targets, const std::vector<Path>& walks,
                                       bool return_home) {
  if (walks.size() != robots.size())
    return testing::AssertionFailure() << walks.size() << " walks for " << robots.size() << " robots";
  for (std::size_t i = 0; i < walks.size(); ++i) {
    const std::string defect = describeWalkDefect(graph, walks[i]);
    if (!defect.empty()) return testing::AssertionFailure() << "robot " << i << ": " << defect;
    if (walks[i].front() != robots[i].current)
      return testing::AssertionFailure() << "robot " << i << " starts at " << walks[i].front();
    if (return_home && walks[i].back() != robots[i].home)
      return testing::AssertionFailure() << "robot " << i << " ends at " << walks[i].back() << ", not at home";
  }
  for (VertexId v : targets) {
    bool found = false;
    for (const Path& walk : walks) found = found || std::find(walk.begin(), walk.end(), v) != walk.end();
    if (!found) return testing::AssertionFailure() << "target " << v << " is on no walk";
  }
  return testing::AssertionSuccess();
}

int maxLength(const std::vector<Path>& walks) {
  int longest = 0;
  for (const Path& walk : walks) longest = std::max(longest, pathLength(walk));
  return longest;
}

TEST(Replan, CorridorOutAndBack) {
  const NavigationGraph graph(gridFromRows({"....."}));  // ids 0..4
  const AllPairsPaths paths(graph);
  const std::vector<ReplanRobot> robots{{0, 0}};
  const std::vector<Path> walks = replanWalks(graph, paths, robots, {4});
  EXPECT_TRUE(isValidReplan(graph, robots, {4}, walks, true));
  EXPECT_EQ(walks[0], Path({0, 1, 2, 3, 4, 3, 2, 1, 0}));
}

TEST(Replan, EachRobotTakesTheNearTarget) {
  // Robots at both ends of a corridor, targets next to each: the optimum (max length 2) gives each its neighbour.
  const NavigationGraph graph(gridFromRows({"....."}));
  const AllPairsPaths paths(graph);
  const std::vector<ReplanRobot> robots{{0, 0}, {4, 4}};
  const std::vector<Path> walks = replanWalks(graph, paths, robots, {1, 3});
  EXPECT_TRUE(isValidReplan(graph, robots, {1, 3}, walks, true));
  EXPECT_EQ(maxLength(walks), 2);
}

TEST(Replan, MidFlightRobotGoesOnThenHome) {
  // Robot at 2, home 0, target 4: the shortest such walk is 2 -> 4 -> 0, 2 + 4 moves.
  const NavigationGraph graph(gridFromRows({"....."}));
  const AllPairsPaths paths(graph);
  const std::vector<ReplanRobot> robots{{2, 0}};
  const std::vector<Path> walks = replanWalks(graph, paths, robots, {4});
  EXPECT_TRUE(isValidReplan(graph, robots, {4}, walks, true));
  EXPECT_EQ(pathLength(walks[0]), 6);
}

TEST(Replan, NoTargetsMeansFlyHome) {
  const NavigationGraph graph(gridFromRows({"...", "#..", "..."}));
  const AllPairsPaths paths(graph);
  const std::vector<ReplanRobot> robots{{8, 0}, {5, 5}};
  const std::vector<Path> walks = replanWalks(graph, paths, robots, {});
  EXPECT_TRUE(isValidReplan(graph, robots, {}, walks, true));
  EXPECT_EQ(pathLength(walks[0]), paths.distance(8, 0));
  EXPECT_EQ(walks[1], Path({5}));
}

TEST(Replan, OpenWalksNeedNotReturn) {
  // Robot at 2 of a corridor, targets at both ends, no return: the best open walk goes to one end, then the
  // other, 2 + 4 = 6 moves.
  const NavigationGraph graph(gridFromRows({"....."}));
  const AllPairsPaths paths(graph);
  const std::vector<ReplanRobot> robots{{2, 2}};
  const std::vector<Path> walks = replanWalks(graph, paths, robots, {0, 4}, false);
  EXPECT_TRUE(isValidReplan(graph, robots, {0, 4}, walks, false));
  EXPECT_EQ(pathLength(walks[0]), 6);
}

TEST(Replan, TargetsWhereRobotsAreNeedNoDetour) {
  const NavigationGraph graph(gridFromRows({"....."}));
  const AllPairsPaths paths(graph);
  const std::vector<ReplanRobot> robots{{3, 0}};
  const std::vector<Path> walks = replanWalks(graph, paths, robots, {3, 0, 3});
  EXPECT_EQ(walks[0], Path({3, 2, 1, 0}));
}

TEST(Replan, SurvivorsFinishACoveragePlan) {
  // Plan 3 robots on a thesis map, let robot 1 fail after 3 moves and the others after 4; the survivors'
  // replanned walks cover everything the flown prefixes missed and end at home.
  const NavigationGraph graph(loadMap(std::string(SWARM_COVERAGE_SOURCE_DIR) + "/maps/omega2_6x6.txt"));
  const std::vector<VertexId> starts{graph.vertices().front(), graph.vertices()[10], graph.vertices().back()};
  PlannerOptions options;
  options.time_limit_s = 0.05;
  const CoveragePlanResult plan = planCoverage(graph, starts, PlannerAlgorithm::kGreedyFloydWarshallFast, options);
  ASSERT_TRUE(testing_support::isValidClosedCoverage(graph, starts, plan.plan.walks));
  std::vector<Path> flown;
  for (std::size_t i = 0; i < 3; ++i) {
    const Path& walk = plan.plan.walks[i];
    const std::size_t moves = std::min<std::size_t>(i == 1 ? 3 : 4, walk.size() - 1);
    flown.emplace_back(walk.begin(), walk.begin() + static_cast<std::ptrdiff_t>(moves + 1));
  }
  const std::vector<VertexId> unvisited = unvisitedVertices(graph, flown);
  ASSERT_FALSE(unvisited.empty());
  const AllPairsPaths paths(graph);
  const std::vector<ReplanRobot> survivors{{flown[0].back(), starts[0]}, {flown[2].back(), starts[2]}};
  const std::vector<Path> walks = replanWalks(graph, paths, survivors, unvisited);
  EXPECT_TRUE(isValidReplan(graph, survivors, unvisited, walks, true));
  std::vector<Path> all{flown[0], flown[1], flown[2], walks[0], walks[1]};
  EXPECT_TRUE(unvisitedVertices(graph, all).empty());
}

TEST(Replan, UnvisitedVerticesInIdOrder) {
  const NavigationGraph graph(gridFromRows({"..#", "..."}));  // vertices 0 1 3 4 5
  EXPECT_EQ(unvisitedVertices(graph, {{0, 1}, {4}}), std::vector<VertexId>({3, 5}));
  EXPECT_EQ(unvisitedVertices(graph, {}), std::vector<VertexId>({0, 1, 3, 4, 5}));
  EXPECT_THROW(unvisitedVertices(graph, {{7}}), std::out_of_range);
}

TEST(Replan, RejectsBrokenInput) {
  const NavigationGraph graph(gridFromRows({"..#.."}));  // two components: {0, 1} and {3, 4}
  const AllPairsPaths paths(graph);
  EXPECT_THROW(replanWalks(graph, paths, {}, {0}), std::invalid_argument);
  EXPECT_THROW(replanWalks(graph, paths, {{2, 0}}, {0}), std::invalid_argument);  // current on the obstacle
  EXPECT_THROW(replanWalks(graph, paths, {{0, 0}}, {2}), std::invalid_argument);  // target on the obstacle
  EXPECT_THROW(replanWalks(graph, paths, {{0, 0}}, {4}), std::invalid_argument);  // target out of reach
  EXPECT_THROW(replanWalks(graph, paths, {{0, 3}}, {1}), std::invalid_argument);  // home out of reach
  EXPECT_NO_THROW(replanWalks(graph, paths, {{0, 0}, {4, 4}}, {1, 3}));
}

}  // namespace
}  // namespace swarm_coverage
