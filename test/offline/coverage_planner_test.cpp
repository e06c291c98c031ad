#include "swarm_coverage/offline/coverage_planner.h"

#include <gtest/gtest.h>

#include "offline/plan_checker.h"

namespace swarm_coverage {
namespace {

using testing_support::gridFromRows;
using testing_support::isValidClosedCoverage;

TEST(CoveragePlanner, NamesRoundTrip) {
  const std::vector<std::string> names = algorithmNames();
  ASSERT_EQ(names.size(), 6u);
  for (const std::string& name : names) {
    PlannerAlgorithm algorithm;
    ASSERT_TRUE(parseAlgorithm(name, &algorithm)) << name;
    EXPECT_EQ(algorithmName(algorithm), name);
  }
  PlannerAlgorithm algorithm = PlannerAlgorithm::kImproved;
  EXPECT_FALSE(parseAlgorithm("greedy", &algorithm));
  EXPECT_EQ(algorithm, PlannerAlgorithm::kImproved);
  EXPECT_EQ(algorithmName(PlannerAlgorithm::kGreedyFloydWarshall), "greedy-fw");
}

TEST(CoveragePlanner, DefaultDependsOnMapSize) {
  EXPECT_EQ(defaultAlgorithm(100), PlannerAlgorithm::kImproved);
  EXPECT_EQ(defaultAlgorithm(kMaxAllPairsVertices), PlannerAlgorithm::kImproved);
  EXPECT_EQ(defaultAlgorithm(kMaxAllPairsVertices + 1), PlannerAlgorithm::kPartition);
}

TEST(CoveragePlanner, EveryAlgorithmPlansAValidCoverageAboveTheBound) {
  const NavigationGraph graph(gridFromRows({".....#..", ".##.....", "..#.###.", "........", "###.#...", "....#.#."}));
  const std::vector<VertexId> starts = {0, 0, 47};
  PlannerOptions options;
  options.time_limit_s = 0.1;
  int greedy_fast = -1;
  for (const std::string& name : algorithmNames()) {
    PlannerAlgorithm algorithm;
    ASSERT_TRUE(parseAlgorithm(name, &algorithm));
    const CoveragePlanResult result = planCoverage(graph, starts, algorithm, options);
    EXPECT_EQ(result.algorithm, algorithm);
    EXPECT_EQ(result.plan.status, PlanStatus::kComplete) << name;
    EXPECT_TRUE(isValidClosedCoverage(graph, starts, result.plan.walks)) << name;
    const int longest = computePathMetrics(result.plan.walks).max_length;
    EXPECT_GE(longest, result.lower_bound.value) << name;
    EXPECT_GT(result.lower_bound.value, 0);
    if (algorithm == PlannerAlgorithm::kGreedyFloydWarshallFast) greedy_fast = longest;
    if (algorithm == PlannerAlgorithm::kImproved) {
      EXPECT_LE(longest, greedy_fast);
    }
  }
}

TEST(CoveragePlanner, ImprovedWithASharedStartIsValidAndSeedDeterministic) {
  // A shared start takes the giant-tour split path of planImproved as well; the round cap ends the search long
  // before the budget on this map, so two runs with one seed agree.
  const NavigationGraph graph(
      gridFromRows({"..##....", "...#....", ".#......", ".##...#.", "...##...", "..#...#.", "##.##.#.", "........"}));
  for (int robots : {2, 3, 5}) {
    const std::vector<VertexId> starts(static_cast<std::size_t>(robots), 0);
    PlannerOptions options;
    options.time_limit_s = 5.0;
    const CoveragePlanResult first = planCoverage(graph, starts, PlannerAlgorithm::kImproved, options);
    const CoveragePlanResult second = planCoverage(graph, starts, PlannerAlgorithm::kImproved, options);
    const CoveragePlanResult greedy = planCoverage(graph, starts, PlannerAlgorithm::kGreedyFloydWarshallFast, options);
    EXPECT_TRUE(isValidClosedCoverage(graph, starts, first.plan.walks)) << robots;
    EXPECT_EQ(first.plan.walks, second.plan.walks) << robots;
    const int longest = computePathMetrics(first.plan.walks).max_length;
    EXPECT_GE(longest, first.lower_bound.value) << robots;
    EXPECT_LE(longest, computePathMetrics(greedy.plan.walks).max_length) << robots;
  }
}

TEST(CoveragePlanner, MatrixPlannersRefuseHugeMaps) {
  const NavigationGraph graph(GridMap(80, 80));
  EXPECT_THROW(planCoverage(graph, {0}, PlannerAlgorithm::kGreedyFloydWarshallFast), std::invalid_argument);
  EXPECT_THROW(planCoverage(graph, {0}, PlannerAlgorithm::kImproved), std::invalid_argument);
  EXPECT_THROW(planCoverage(graph, {0}, PlannerAlgorithm::kGreedyFloydWarshall), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
