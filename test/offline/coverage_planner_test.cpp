#include "swarm_coverage/offline/coverage_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>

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

/// Sorted tour lengths of a plan's walks, longest first.
std::vector<long> sortedWalkLengths(const OfflinePlan& plan) {
  std::vector<long> key;
  for (const Path& walk : plan.walks) key.push_back(static_cast<long>(walk.size()) - 1);
  std::sort(key.begin(), key.end(), std::greater<long>());
  return key;
}

TEST(CoveragePlanner, ImprovedIsMonotoneInItsWorkAndReproducible) {
  // Only the outer sequence of "improved" is bounded (here by a step cap, the budget unbounded): a run allowed more
  // steps goes through the same states first and keeps its best, so its plan is never longer (leximax), and one cap
  // gives one plan. Spread and shared starts, on two small maps with rooms and dead ends.
  const std::vector<NavigationGraph> graphs = {
      NavigationGraph(gridFromRows({"...#......", ".#.#.####.", ".#...#....", ".####.#.#.", "......#.#.", "##.#.##.#.",
                                    "...#......"})),
      NavigationGraph(gridFromRows({"....#....", "....#....", "........#", "....#....", "##.###.##", "....#....",
                                    "........."}))};
  int improved_somewhere = 0;
  for (std::size_t g = 0; g < graphs.size(); ++g) {
    const NavigationGraph& graph = graphs[g];
    const std::vector<VertexId>& cells = graph.vertices();
    const std::vector<std::vector<VertexId>> start_sets = {
        {cells.front(), cells.back()},
        {cells.front(), cells[cells.size() / 2], cells.back()},
        {cells.front(), cells[cells.size() / 3], cells[2 * cells.size() / 3], cells.back()},
        {cells[5], cells[5], cells[5]}};
    for (const std::vector<VertexId>& starts : start_sets) {
      PlannerOptions options;
      options.time_limit_s = std::numeric_limits<double>::infinity();
      std::vector<long> previous;
      for (long steps = 0; steps <= 10; ++steps) {
        options.max_steps = steps;
        const CoveragePlanResult result = planCoverage(graph, starts, PlannerAlgorithm::kImproved, options);
        ASSERT_TRUE(isValidClosedCoverage(graph, starts, result.plan.walks)) << g << " steps " << steps;
        const std::vector<long> key = sortedWalkLengths(result.plan);
        EXPECT_GE(key[0], result.lower_bound.value);
        if (!previous.empty()) {
          EXPECT_LE(key[0], previous[0]) << "map " << g << ", " << starts.size() << " robots, steps " << steps;
          improved_somewhere += key[0] < previous[0] ? 1 : 0;
        }
        if (steps == 4 || steps == 10) {
          const CoveragePlanResult again = planCoverage(graph, starts, PlannerAlgorithm::kImproved, options);
          EXPECT_EQ(again.plan.walks, result.plan.walks) << "map " << g << ", steps " << steps;
        }
        previous = key;
      }
    }
  }
  // The property is not vacuous: more steps did shorten some plans.
  EXPECT_GE(improved_somewhere, 3);
}

TEST(CoveragePlanner, MatrixPlannersRefuseHugeMaps) {
  const NavigationGraph graph(GridMap(80, 80));
  EXPECT_THROW(planCoverage(graph, {0}, PlannerAlgorithm::kGreedyFloydWarshallFast), std::invalid_argument);
  EXPECT_THROW(planCoverage(graph, {0}, PlannerAlgorithm::kImproved), std::invalid_argument);
  EXPECT_THROW(planCoverage(graph, {0}, PlannerAlgorithm::kGreedyFloydWarshall), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
