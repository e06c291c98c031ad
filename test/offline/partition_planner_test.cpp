#include "swarm_coverage/offline/partition_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>

#include "offline/plan_checker.h"
#include "swarm_coverage/offline/lower_bound.h"

namespace swarm_coverage {
namespace {

using testing_support::gridFromRows;
using testing_support::isValidClosedCoverage;

TEST(GrowBalancedRegions, SplitsACorridorByWeight) {
  const NavigationGraph graph(gridFromRows({"......"}));
  EXPECT_EQ(growBalancedRegions(graph, {0, 5}, {1.0, 1.0}), std::vector<std::vector<VertexId>>({{0, 1, 2}, {3, 4, 5}}));
  EXPECT_EQ(growBalancedRegions(graph, {0, 5}, {2.0, 1.0}), std::vector<std::vector<VertexId>>({{0, 1, 2, 3}, {4, 5}}));
}

TEST(GrowBalancedRegions, SharedStartIsInEveryRegionAndRegionsAreConnected) {
  const NavigationGraph graph(gridFromRows({"....."}));
  EXPECT_EQ(growBalancedRegions(graph, {2, 2}, {1.0, 1.0}), std::vector<std::vector<VertexId>>({{2, 3, 4}, {0, 1, 2}}));
  const NavigationGraph maze(gridFromRows({"......", ".##.#.", "...#..", "#.....", "..##.#"}));
  const std::vector<VertexId> starts = {0, 5, 25};
  const auto regions = growBalancedRegions(maze, starts, {1.0, 1.0, 1.0});
  std::vector<int> owners(maze.cellCount(), 0);
  for (std::size_t i = 0; i < regions.size(); ++i) {
    GridMap map(maze.map().width(), maze.map().height(), true);
    for (VertexId v : regions[i]) {
      map.setBlocked(v, false);
      ++owners[v];
    }
    EXPECT_EQ(NavigationGraph(map).components().count(), 1) << "region " << i;
    EXPECT_TRUE(std::binary_search(regions[i].begin(), regions[i].end(), starts[i]));
  }
  for (VertexId v : maze.vertices()) EXPECT_EQ(owners[v], 1) << v;
}

TEST(GrowBalancedRegions, RejectsBadArguments) {
  const NavigationGraph graph(gridFromRows({"..#"}));
  EXPECT_THROW(growBalancedRegions(graph, {0}, {1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(growBalancedRegions(graph, {0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(growBalancedRegions(graph, {2}, {1.0}), std::invalid_argument);
}

TEST(FarthestPointStarts, SpreadsAlongACorridor) {
  const NavigationGraph graph(gridFromRows({"#....."}));
  EXPECT_EQ(farthestPointStarts(graph, 3), std::vector<VertexId>({1, 5, 3}));
  EXPECT_THROW(farthestPointStarts(graph, 0), std::invalid_argument);
}

// Valid plans between the proven bound and a bounded gap above it (a planner that returned valid but wasteful
// walks, e.g. depth-first walks of 2 (|R| - 1) moves per region, would break the gap).
TEST(PlanPartitioned, ValidClosedCoverageNotBelowTheBound) {
  const std::vector<GridMap> maps = {
      GridMap(12, 10),
      gridFromRows({".....#..", ".##.....", "..#.###.", "........", "###.#...", "....#.#."}),
  };
  for (const GridMap& map : maps) {
    const NavigationGraph graph(map);
    const AllPairsPaths d(graph);
    for (int robots : {1, 3, 5}) {
      for (const std::vector<VertexId>& starts :
           {farthestPointStarts(graph, robots), std::vector<VertexId>(robots, graph.vertices()[0])}) {
        PartitionOptions options;
        options.time_limit_s = 0.05;
        const OfflinePlan plan = planPartitioned(graph, starts, options);
        EXPECT_EQ(plan.status, PlanStatus::kComplete);
        EXPECT_TRUE(isValidClosedCoverage(graph, starts, plan.walks));
        const int bound = closedWalkLowerBound(graph, starts, d).value;
        const int longest = computePathMetrics(plan.walks).max_length;
        EXPECT_GE(longest, bound);
        // Worst seen 1.67 (a shared start on the irregular map); depth-first walks would give about 1.95.
        EXPECT_LE(longest, (robots == 1 ? 1.1 : 1.75) * bound) << robots << " robots";
      }
    }
  }
}

TEST(PlanPartitioned, MovesCellsIntoARegionSealedInByGrowth) {
  // Robot 1 starts at the far end of a corridor, robot 0 just inside the room: growth seals robot 1 into
  // the corridor (robot 0 claims the corridor's mouth early); boundary moves then hand room cells to robot 1
  // until robot 0 holds at most 3% more than the mean of 16 cells.
  const NavigationGraph graph(gridFromRows({
      "#######.....",
      "#######.....",
      "............",
      "#######.....",
      "#######.....",
  }));
  const std::vector<VertexId> starts = {2 * 12 + 8, 2 * 12 + 0};
  const auto grown = growBalancedRegions(graph, starts, {1.0, 1.0});
  EXPECT_LE(grown[1].size(), 7u);
  EXPECT_GE(grown[0].size(), 25u);
  PartitionOptions options;
  options.time_limit_s = 2.0;  // ends long before: the moves must not be cut by a loaded machine
  options.max_cycles = 0;      // the first phases only (the anytime cycles' chains would move cells too)
  options.rebalance_by_length = false;
  const OfflinePlan plan = planPartitioned(graph, starts, options);
  EXPECT_EQ(plan.status, PlanStatus::kComplete);
  EXPECT_TRUE(isValidClosedCoverage(graph, starts, plan.walks));
  const std::set<VertexId> robot1(plan.walks[1].begin(), plan.walks[1].end());
  EXPECT_GE(robot1.size(), 15u);
  // Balanced by tour length instead, the corridor's cells count double (each is passed twice): robot 1 gets
  // fewer cells than with equal counts, and the longest walk is shorter (the new partition is kept only then).
  options.rebalance_by_length = true;
  const OfflinePlan by_length = planPartitioned(graph, starts, options);
  EXPECT_TRUE(isValidClosedCoverage(graph, starts, by_length.walks));
  const std::set<VertexId> robot1_by_length(by_length.walks[1].begin(), by_length.walks[1].end());
  EXPECT_LT(robot1_by_length.size(), robot1.size());
  EXPECT_GT(robot1_by_length.size(), 8u);  // still more than the corridor and the room's first column cell
  EXPECT_LT(computePathMetrics(by_length.walks).max_length, computePathMetrics(plan.walks).max_length);
}

TEST(RegionWithMargin, AddsLayersAroundTheRegionUpToItsLimits) {
  const NavigationGraph graph(gridFromRows({"....", "....", "...#"}));
  const std::vector<VertexId> top_row{0, 1, 2, 3};
  EXPECT_EQ(regionWithMargin(graph, top_row, 1, 100), std::vector<VertexId>({0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(regionWithMargin(graph, top_row, 5, 100), std::vector<VertexId>({0, 1, 2, 3, 4, 5, 6, 7}));  // |R| beyond
  const std::vector<VertexId> two_rows{0, 1, 2, 3, 4, 5, 6, 7};
  EXPECT_EQ(regionWithMargin(graph, two_rows, 5, 100), std::vector<VertexId>({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
  EXPECT_EQ(regionWithMargin(graph, top_row, 5, 2), std::vector<VertexId>({0, 1, 2, 3, 4, 5}));  // 2 beyond
  EXPECT_EQ(regionWithMargin(graph, {0}, 5, 100), std::vector<VertexId>({0, 1}));
  EXPECT_EQ(regionWithMargin(graph, top_row, 0, 100), top_row);
}

TEST(PlanPartitioned, SplitsARegionTooLargeForOneMatrix) {
  // One robot on 4900 free cells > kMaxRegionMatrixVertices: the region is planned in pieces whose closed
  // walks are spliced where they run side by side; one valid closed walk covering everything, with no more
  // than a few moves beyond the pieces' own (the star join through the start cost 2 x the way to each seed).
  const NavigationGraph graph(GridMap(70, 70));
  ASSERT_GT(graph.vertexCount(), kMaxRegionMatrixVertices);
  PartitionOptions options;
  options.time_limit_s = 0.1;
  options.balance_iterations = 1;
  options.work_only = true;  // the first tours' kicks counted, not timed: the same walk on any machine
  options.max_cycles = 0;
  const OfflinePlan plan = planPartitioned(graph, {35 * 70 + 35}, options);
  EXPECT_EQ(plan.status, PlanStatus::kComplete);
  EXPECT_TRUE(isValidClosedCoverage(graph, {35 * 70 + 35}, plan.walks));
  EXPECT_GE(pathLength(plan.walks[0]), 4900);
  // Within 5 % of the 4900 cells; a star join would add twice the way to two seeds near the corners (> 240).
  EXPECT_LE(pathLength(plan.walks[0]), 4900 * 105 / 100);
  EXPECT_EQ(farthestPointStarts(graph, 2, 35 * 70 + 35)[0], 35 * 70 + 35);
  EXPECT_THROW(farthestPointStarts(NavigationGraph(gridFromRows({".#"})), 1, 1), std::invalid_argument);
}

TEST(PlanPartitioned, SmallMapsDependOnlyOnTheSeedAndComeCloseToTheBound) {
  // A free 20x20 room with 4 spread starts: the search ends long before the generous budget (at the cycle cap,
  // or earlier near the bound), so two runs with one seed give the same walks; the longest walk is within 10 %
  // of the proven bound (400 cells / 4 robots: at least 100 moves each).
  const NavigationGraph graph(GridMap(20, 20));
  const AllPairsPaths d(graph);
  const std::vector<VertexId> starts = farthestPointStarts(graph, 4);
  PartitionOptions options;
  options.time_limit_s = 30.0;
  options.max_cycles = 6;
  const OfflinePlan first = planPartitioned(graph, starts, options);
  const OfflinePlan second = planPartitioned(graph, starts, options);
  EXPECT_TRUE(isValidClosedCoverage(graph, starts, first.walks));
  EXPECT_EQ(first.walks, second.walks);
  const int bound = closedWalkLowerBound(graph, starts, d).value;
  EXPECT_GE(bound, 100);
  EXPECT_LE(computePathMetrics(first.walks).max_length, 1.10 * bound);
}

/// A rooms x rooms grid of rooms of 5x5 cells with walls between them and a one-cell door in each wall, some
/// doors closed (every `closed`-th door between two rows of rooms, but not in the first column: connected), so
/// that regions and tours are irregular.
GridMap roomsMap(int rooms, int closed) {
  const int width = rooms * 6 - 1;
  GridMap map(width, width);
  int wall = 0;
  for (int r = 0; r < width; ++r) {
    for (int c = 0; c < width; ++c) {
      const bool wall_row = r % 6 == 5;
      const bool wall_col = c % 6 == 5;
      if (!wall_row && !wall_col) continue;
      const bool door = (wall_row && !wall_col && c % 6 == 2) || (wall_col && !wall_row && r % 6 == 2);
      const bool may_close = wall_row && c / 6 > 0;  // each row of rooms and the first column stay connected
      if (door && (!may_close || ++wall % closed != 0)) continue;
      map.setBlocked(map.idOf(r, c), true);
    }
  }
  return map;
}

/// Open areas of `side` x `side` cells in a grid of `areas` x `areas`, each joined to its right and lower
/// neighbour by a passage of `width` cells in the middle of the wall between them (the passages maps of
/// scripts/structured_maps.py in small).
GridMap passagesMap(int areas, int side, int width) {
  const int size = areas * (side + 1) - 1;
  GridMap map(size, size);
  for (int r = 0; r < size; ++r) {
    for (int c = 0; c < size; ++c) {
      const bool wall_row = r % (side + 1) == side;
      const bool wall_col = c % (side + 1) == side;
      if (!wall_row && !wall_col) continue;
      const int along = wall_row ? c % (side + 1) : r % (side + 1);
      const bool passage = !(wall_row && wall_col) && along >= (side - width) / 2 && along < (side - width) / 2 + width;
      if (!passage) map.setBlocked(map.idOf(r, c), true);
    }
  }
  return map;
}

TEST(PlanPartitioned, WorkOnlyIsMonotoneInItsCyclesAndReproducible) {
  // With work_only (the CLI's partition), every phase is counted in work and the budget only ends the anytime
  // cycles (here a cycle cap stands for it, the budget unbounded): a run allowed more cycles passes through the
  // same states first and keeps only leximax-shorter ones (continuations, ejection chains, partitions by
  // measured lengths), so its longest tour is never longer, and one cap gives one plan. Rooms with doors and dead
  // ends, and open areas joined by narrow passages; 2, 4 and 9 spread starts.
  int shortened = 0;
  int chains_kept = 0;
  const std::vector<GridMap> maps = {roomsMap(5, 2), roomsMap(5, 5), passagesMap(4, 7, 2)};
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const NavigationGraph graph(maps[m]);
    for (int robots : {2, 4, 9}) {
      if (robots == 9 && m < 2) continue;  // (time)
      const std::vector<VertexId> starts = farthestPointStarts(graph, robots);
      PartitionOptions options;
      options.time_limit_s = std::numeric_limits<double>::infinity();
      options.work_only = true;
      long previous = -1;
      for (int cycles = 0; cycles <= 4; ++cycles) {
        PartitionStats stats;
        options.stats = &stats;
        options.max_cycles = cycles;
        const OfflinePlan plan = planPartitioned(graph, starts, options);
        ASSERT_TRUE(isValidClosedCoverage(graph, starts, plan.walks)) << robots << " robots, cycles " << cycles;
        // Each region's tour lists its own cells only (the walks may cross the neighbours' margins).
        std::vector<int> listed(graph.cellCount(), 0);
        for (const Path& tour : plan.tours) {
          for (VertexId v : std::set<VertexId>(tour.begin(), tour.end())) ++listed[v];
        }
        for (VertexId v : graph.vertices()) {
          EXPECT_EQ(listed[v], 1) << "vertex " << v << ", " << robots << " robots, cycles " << cycles;
        }
        const long longest = computePathMetrics(plan.walks).max_length;
        if (previous >= 0) {
          EXPECT_LE(longest, previous) << "map " << m << ", " << robots << " robots, cycles " << cycles;
          shortened += longest < previous ? 1 : 0;
        }
        if (cycles == 1 || cycles == 4) {
          EXPECT_EQ(planPartitioned(graph, starts, options).walks, plan.walks)
              << robots << " robots, cycles " << cycles;
        }
        if (cycles == 4) chains_kept += stats.chains_kept;
        previous = longest;
      }
    }
  }
  // Not vacuous: more cycles did shorten some plans, and some chains were kept.
  EXPECT_GE(shortened, 3);
  EXPECT_GE(chains_kept, 1);
}

TEST(PlanPartitioned, GoesOnWhileAboveTheNearBoundAndStopsNearIt) {
  // Far above the bound the anytime cycles do not stop for want of progress: with a bound far below any plan
  // (2 moves, still a valid lower bound) every allowed cycle runs. Given the plan's own longest tour as the
  // bound, the plan is within 1.05 of it and the search stops after a few fruitless cycles.
  const NavigationGraph graph(passagesMap(4, 7, 2));
  const std::vector<VertexId> starts = farthestPointStarts(graph, 6);
  PartitionOptions options;
  options.time_limit_s = std::numeric_limits<double>::infinity();
  options.work_only = true;
  options.max_cycles = 30;
  options.lower_bound = 2;
  PartitionStats far;
  options.stats = &far;
  const OfflinePlan plan = planPartitioned(graph, starts, options);
  ASSERT_TRUE(isValidClosedCoverage(graph, starts, plan.walks));
  EXPECT_EQ(far.cycles, 30);
  EXPECT_EQ(far.bound, 2);
  const long longest = computePathMetrics(plan.walks).max_length;
  EXPECT_LE(longest, far.first_longest);
  options.lower_bound = static_cast<int>(longest) - 2;  // the plan ends within 1.05 of it
  ASSERT_LE(longest, 1.05 * options.lower_bound);
  PartitionStats near;
  options.stats = &near;
  planPartitioned(graph, starts, options);
  EXPECT_LT(near.cycles, far.cycles);
  EXPECT_GE(near.cycles, 3);
  // The default bound is the counting bound: even ceil((|V| - k) / N) + 1.
  options.lower_bound = 0;
  options.max_cycles = 0;
  PartitionStats counting;
  options.stats = &counting;
  planPartitioned(graph, starts, options);
  EXPECT_EQ(counting.bound, closedWalkLowerBound(graph, starts, AllPairsPaths(graph)).counting);
}

TEST(PlanPartitioned, ReportsUnreachableCells) {
  const NavigationGraph graph(gridFromRows({"..#."}));
  const OfflinePlan plan = planPartitioned(graph, {0});
  EXPECT_EQ(plan.status, PlanStatus::kStuck);
  EXPECT_EQ(plan.unvisited, 1);
  EXPECT_EQ(plan.walks, std::vector<Path>({{0, 1, 0}}));
}

}  // namespace
}  // namespace swarm_coverage
