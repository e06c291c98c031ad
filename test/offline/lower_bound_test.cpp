#include "swarm_coverage/offline/lower_bound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "offline/exact_solver.h"
#include "offline/plan_checker.h"
#include "swarm_coverage/offline/partition_planner.h"
#include "swarm_coverage/offline/shortest_path_source.h"

namespace swarm_coverage {
namespace {

using testing_support::gridFromRows;

CoverageLowerBound boundOf(const NavigationGraph& graph, const std::vector<VertexId>& starts) {
  const AllPairsPaths d(graph);
  return closedWalkLowerBound(graph, starts, d);
}

TEST(LowerBound, HandValues) {
  // 2x2, one robot: counting 3/1 + 1 = 4 (even), distance 2 * 2 = 4; the optimum is 4.
  const NavigationGraph square(gridFromRows({"..", ".."}));
  CoverageLowerBound b = boundOf(square, {0});
  EXPECT_EQ(b.counting, 4);
  EXPECT_EQ(b.distance, 4);
  EXPECT_EQ(b.value, 4);
  EXPECT_EQ(testing_support::exactMinMaxCoverage(square, {0}), 4);
  EXPECT_EQ(b.colour, 4);  // 1 black cell besides the start, 2 white
  // Corridor of 5 from its end: counting 4 + 1 = 5 -> 6 (parity), colour 2 * 2 = 4, distance 2 * 4 = 8.
  const NavigationGraph corridor(gridFromRows({"....."}));
  b = boundOf(corridor, {0});
  EXPECT_EQ(b.counting, 6);
  EXPECT_EQ(b.colour, 4);
  EXPECT_EQ(b.distance, 8);
  EXPECT_EQ(b.value, 8);
  // 3x3, two robots at the centre: counting ceil(8 / 2) + 1 = 5 -> 6; distance 2 * 2 = 4.
  const NavigationGraph grid(gridFromRows({"...", "...", "..."}));
  b = boundOf(grid, {4, 4});
  EXPECT_EQ(b.counting, 6);
  EXPECT_EQ(b.distance, 4);
  EXPECT_EQ(b.value, 6);
  // Two distinct starts count as covered: 7 others over 2 robots -> 4 + 1 = 5 -> 6.
  EXPECT_EQ(boundOf(grid, {0, 8}).counting, 6);
  // A plus shape from its centre, one robot: 4 white arms around 1 black centre; counting 4 + 1 = 5 -> 6,
  // distance 2, colour 2 * 4 = 8: the robot must come back through the centre between arms (optimum 8).
  const NavigationGraph plus(gridFromRows({"#.#", "...", "#.#"}));
  b = boundOf(plus, {4});
  EXPECT_EQ(b.counting, 6);
  EXPECT_EQ(b.colour, 8);
  EXPECT_EQ(b.value, 8);
  EXPECT_EQ(testing_support::exactMinMaxCoverage(plus, {4}), 8);
  // Only starts: nothing to count.
  EXPECT_EQ(boundOf(NavigationGraph(gridFromRows({".."})), {0, 1}).value, 0);
}

TEST(LowerBound, IgnoresUnreachableVerticesAndRejectsBadStarts) {
  const NavigationGraph graph(gridFromRows({"..#..."}));
  EXPECT_EQ(boundOf(graph, {0}).value, 2);
  EXPECT_THROW(boundOf(graph, {2}), std::invalid_argument);
  EXPECT_THROW(boundOf(graph, {}), std::invalid_argument);
}

// Every connected map on a 3x3 and a 2x4 grid with 2..9 free cells; 1 robot, 2 robots sharing a start and
// 2 robots at the first and last free cell: the bound never exceeds the brute-force optimum, and it is tight
// on a good part of them.
TEST(LowerBound, NeverExceedsTheBruteForceOptimum) {
  int instances = 0;
  int tight = 0;
  for (const auto& size : std::vector<std::pair<int, int>>{{3, 3}, {4, 2}}) {
    const int cells = size.first * size.second;
    for (int mask = 0; mask < (1 << cells); ++mask) {
      GridMap map(size.first, size.second);
      for (int c = 0; c < cells; ++c) map.setBlocked(c, (mask >> c) & 1);
      const NavigationGraph graph(map);
      if (graph.vertexCount() < 2 || graph.components().count() != 1) continue;
      const VertexId first = graph.vertices().front();
      const VertexId last = graph.vertices().back();
      for (const std::vector<VertexId>& starts :
           std::vector<std::vector<VertexId>>{{first}, {first, first}, {first, last}}) {
        const int optimum = testing_support::exactMinMaxCoverage(graph, starts);
        const int bound = boundOf(graph, starts).value;
        ASSERT_LE(bound, optimum) << "map mask " << mask << " on " << size.first << "x" << size.second;
        EXPECT_EQ(optimum % 2, 0);
        ++instances;
        tight += bound == optimum ? 1 : 0;
      }
    }
  }
  EXPECT_GT(instances, 300);
  EXPECT_GT(tight, instances / 4);
}

TEST(LowerBound, DeadEndsHandValues) {
  // Corridor of 5 from its centre: the pendant bridges are (1,0) and (3,4) (the edges at the start do not
  // count), so 4 + 2 over 1 robot -> 7 -> 8, the optimum (two out-and-back trips of 4), while counting gives 6.
  const NavigationGraph corridor(gridFromRows({"....."}));
  CoverageLowerBound b = boundOf(corridor, {2});
  EXPECT_EQ(b.pendant_bridges, 2);
  EXPECT_EQ(b.counting, 6);
  EXPECT_EQ(b.dead_end, 8);
  EXPECT_EQ(b.value, 8);
  EXPECT_EQ(testing_support::exactMinMaxCoverage(corridor, {2}), 8);
  // A 2x2 room with a dead-end corridor of 3 cells off its corner, start in the room: 3 bridges of the
  // corridor; 6 others + 3 = 9 -> 10; the optimum walks round the room and in and out of the corridor: 4 + 6.
  const NavigationGraph room(gridFromRows({"..###", ".....", "#####"}));
  b = boundOf(room, {0});
  EXPECT_EQ(b.pendant_bridges, 3);
  EXPECT_EQ(b.counting, 8);
  EXPECT_EQ(b.dead_end, 10);
  EXPECT_EQ(testing_support::exactMinMaxCoverage(room, {0}), 10);
  // A cycle has no bridge: the two bounds agree.
  b = boundOf(NavigationGraph(gridFromRows({"...", ".#.", "..."})), {0});
  EXPECT_EQ(b.pendant_bridges, 0);
  EXPECT_EQ(b.dead_end, b.counting);
  // The overload without a distance source gives the same bound.
  const CoverageLowerBound by_bfs = closedWalkLowerBound(room, {0});
  EXPECT_EQ(by_bfs.value, 10);
  EXPECT_EQ(by_bfs.distance, boundOf(room, {0}).distance);
}

/// Calls visit(graph, description) for every connected map with at least min_vertices free cells on each
/// width x height grid of `sizes` (every pattern of blocked cells).
template <typename Visit>
void forEachConnectedMap(const std::vector<std::pair<int, int>>& sizes, int min_vertices, Visit visit) {
  for (const auto& size : sizes) {
    const int cells = size.first * size.second;
    for (int mask = 0; mask < (1 << cells); ++mask) {
      GridMap map(size.first, size.second);
      for (int c = 0; c < cells; ++c) map.setBlocked(c, (mask >> c) & 1);
      const NavigationGraph graph(map);
      if (graph.vertexCount() < min_vertices || graph.components().count() != 1) continue;
      visit(graph, "map mask " + std::to_string(mask) + " on " + std::to_string(size.first) + "x" +
                       std::to_string(size.second));
    }
  }
}

/// The small maps the bound parts are checked on against brute force: every connected map of 2x5 and 3x3 cells.
template <typename Visit>
void forEachSmallConnectedMap(int min_vertices, Visit visit) {
  forEachConnectedMap({{5, 2}, {3, 3}}, min_vertices, visit);
}

// The dead-end part against brute force on every connected map of 2x5 and 3x3 cells (trees, rooms with
// corridors) and 1 or 2 robots: never above the optimum, and on the maps with pendant bridges it raises the
// best of the other parts on many instances and is the optimum itself on most tree-shaped ones.
TEST(LowerBound, DeadEndBoundNeverExceedsTheBruteForceOptimumAndIsOftenTighter) {
  int instances = 0;
  int raised = 0;       // dead_end > max(counting, colour, distance)
  int trees = 0;        // maps with |E| = |V| - 1
  int tight_trees = 0;  // ... where dead_end is the optimum
  forEachSmallConnectedMap(3, [&](const NavigationGraph& graph, const std::string& which) {
    const std::vector<VertexId>& v = graph.vertices();
    for (const std::vector<VertexId>& starts : std::vector<std::vector<VertexId>>{
             {v.front()}, {v[v.size() / 2]}, {v.front(), v.back()}, {v[v.size() / 2], v[v.size() / 2]}}) {
      const int optimum = testing_support::exactMinMaxCoverage(graph, starts);
      const CoverageLowerBound b = boundOf(graph, starts);
      ASSERT_LE(b.dead_end, optimum) << which;
      ASSERT_GE(b.dead_end, b.counting) << which;
      ++instances;
      raised += b.dead_end > std::max({b.counting, b.colour, b.distance}) ? 1 : 0;
      if (graph.edgeCount() == graph.vertexCount() - 1 && starts.size() == 1) {
        ++trees;
        tight_trees += b.dead_end == optimum ? 1 : 0;
      }
    }
  });
  EXPECT_GT(instances, 500);
  EXPECT_GT(raised, instances / 5);
  EXPECT_GT(trees, 50);
  EXPECT_GT(tight_trees, 9 * trees / 10);
}

// The reach part against brute force: starts crowded together (the first two vertices), one robot far from
// most cells, on every connected 2x5 and 3x3 map; never above the optimum, and above every other part on some.
TEST(LowerBound, ReachBoundNeverExceedsTheBruteForceOptimum) {
  int instances = 0;
  int raised = 0;  // reach > max(counting, dead_end, colour, distance)
  forEachSmallConnectedMap(4, [&](const NavigationGraph& graph, const std::string& which) {
    const std::vector<VertexId>& v = graph.vertices();
    for (const std::vector<VertexId>& starts :
         std::vector<std::vector<VertexId>>{{v[0], v[1]}, {v[0], v[0], v[1]}, {v[0], v.back(), v[1]}}) {
      const int optimum = testing_support::exactMinMaxCoverage(graph, starts);
      const CoverageLowerBound b = boundOf(graph, starts);
      ASSERT_LE(b.reach, optimum) << which;
      ASSERT_EQ(b.reach % 2, 0) << which;
      ++instances;
      raised += b.reach > std::max({b.counting, b.dead_end, b.colour, b.distance}) ? 1 : 0;
    }
  });
  EXPECT_GT(instances, 500);
  EXPECT_GT(raised, instances / 50);  // 43 of 1215 when written
}

// Part (j) where every other part is below the optimum: a free 5x2 grid, two robots at (0,2) and one at (1,2).
// At L = 4 the robot at (1,2) has L/2 = 2 slots of its own colour, one taken by its start, so it covers at most
// one of (1,0) and (1,4); nobody else reaches them (they are 3 from (0,2), beyond L/2). So L >= 6, the optimum;
// counting gives ceil(8 / 3) + 1 = 4 and the reach flow of (f), which does not tell the colours apart, 4 too.
TEST(LowerBound, LayeredReachHandValues) {
  const NavigationGraph strip(gridFromRows({".....", "....."}));
  const std::vector<VertexId> starts = {2, 2, 7};
  const CoverageLowerBound b = boundOf(strip, starts);
  EXPECT_EQ(b.counting, 4);
  EXPECT_EQ(b.reach, 4);
  EXPECT_EQ(std::max({b.previous, b.cut_vertex, b.cut_colour, b.reach_revisits}), 4);
  EXPECT_EQ(b.reach_layers, 6);
  EXPECT_EQ(b.value, 6);
  EXPECT_EQ(testing_support::exactMinMaxCoverage(strip, starts), 6);
  // One robot in the middle of a 3x3 room (its corners have the start's colour): 4 corners need 4 slots of that
  // colour besides the start, so L/2 - 1 >= 4 and L >= 10 = counting, the optimum.
  const NavigationGraph room(gridFromRows({"...", "...", "..."}));
  const CoverageLowerBound r = boundOf(room, {4});
  EXPECT_EQ(r.reach_layers, 10);
  EXPECT_EQ(testing_support::exactMinMaxCoverage(room, {4}), 10);
}

// Part (j) is left out (0) when its network would pass the work cap, and the other parts still give the bound.
TEST(LowerBound, LayeredReachLeftOutAboveItsWorkCap) {
  GridMap open(120, 120);
  const NavigationGraph graph(open);
  const std::vector<VertexId> starts = farthestPointStarts(graph, 50);
  const CoverageLowerBound b = closedWalkLowerBound(graph, starts);
  EXPECT_EQ(b.reach_layers, 0);
  EXPECT_EQ(b.value, std::max({b.previous, b.cut_vertex, b.cut_colour, b.reach_revisits}));
  EXPECT_GE(b.value, b.counting);
  EXPECT_GT(b.counting, 0);
}

TEST(LowerBound, CutVertexHandValues) {
  // A start between two 2x2 rooms, each behind a one-cell door, one robot. Each room is a cut pair of its door
  // with E = 2 (4 cells + 1 is odd, rounded up: 6 moves from the door), so R = 4 against 2 pendant bridges;
  // the start's two pairs (door and room, E = 3, e = 1 each) add 2 - 1 robot = 1 (g'): R = 5, and (g) gives
  // 10 + 5 + 1 -> 16, the optimum (8 moves per side), where (e) gives 10 + 2 + 1 -> 14.
  const NavigationGraph rooms(gridFromRows({".......", "..###.."}));
  const VertexId start = 3;
  CoverageLowerBound b = boundOf(rooms, {start});
  EXPECT_EQ(b.pendant_bridges, 2);
  EXPECT_EQ(b.dead_end, 14);
  EXPECT_EQ(b.cut_revisits, 5);
  EXPECT_EQ(b.cut_vertex, 16);
  EXPECT_EQ(b.previous, 14);
  EXPECT_EQ(b.value, 16);
  EXPECT_EQ(testing_support::exactMinMaxCoverage(rooms, {start}), 16);
  const CutVertexRevisits cuts = cutVertexRevisits(rooms, {start});
  EXPECT_EQ(cuts.total, 5);
  ASSERT_EQ(cuts.at_starts.size(), 1u);
  EXPECT_EQ(cuts.at_starts[0], std::make_pair(start, 1));
  // Four cut pairs, e = 1 each: each door with its room, and the room's corner next to the door (cells 1 and
  // 5) with the room's other 3 cells (E = 1, 3 + 1 moves); the door's E is then 1 + 1 = 2.
  ASSERT_EQ(cuts.at.size(), 4u);
  for (const auto& cut : cuts.at) {
    EXPECT_TRUE(cut.first == 1 || cut.first == 2 || cut.first == 4 || cut.first == 5) << cut.first;
    EXPECT_EQ(cut.second, 1);
  }
  // Nested: a corridor of 4 cells from its end: the cut pairs of cells 1 and 2 (the start's does not count),
  // E = 1 for cell 3 off cell 2, E = 2 for cells 2, 3 off cell 1 (a corridor of k cells off v costs 2k
  // moves from v), R = 2 = |B|; (g) = 3 + 2 + 1 = 6, the optimum.
  const NavigationGraph corridor(gridFromRows({"...."}));
  b = boundOf(corridor, {0});
  EXPECT_EQ(b.cut_revisits, 2);
  EXPECT_EQ(b.cut_revisits, b.pendant_bridges);
  EXPECT_EQ(b.cut_vertex, 6);
  // Two robots at cells 0 and 3 of a corridor of 6 with a 2x2 room behind a door at its right end: (h) is at
  // least (f) and (g), and not above the optimum.
  const NavigationGraph room_corridor(gridFromRows({"........", "######.."}));
  b = boundOf(room_corridor, {0, 3});
  EXPECT_GE(b.reach_revisits, b.reach);
  EXPECT_GE(b.reach_revisits, b.cut_vertex);
  EXPECT_LE(b.value, testing_support::exactMinMaxCoverage(room_corridor, {0, 3}));
  // Colours: a 3x3 room behind a door cell v (cell 8) that has the colour of the room's corners, start in
  // front of the door (cell 9). A closed excursion from v arrives at the 5 cells of v's colour and at v once
  // more, half of its moves: T >= 2 (5 + 1) = 12 where |C| + 1 = 10, so E = 3, and (g) gives 10 + 3 + 1 = 14,
  // the optimum; (e) and the colour part give 12.
  const NavigationGraph room3(gridFromRows({"...##", ".....", "...##"}));
  b = boundOf(room3, {9});
  EXPECT_EQ(b.cut_revisits, 3);
  EXPECT_EQ(b.dead_end, 12);
  EXPECT_EQ(b.colour, 12);
  EXPECT_EQ(b.previous, 12);
  EXPECT_EQ(b.cut_vertex, 14);
  // (i): 6 cells of v's colour besides the start, and the room's excursions arrive at 12 / 2 = 6 cells of that
  // colour where it has 5: 2 (6 + 1) = 14 as well.
  EXPECT_EQ(b.cut_colour, 14);
  EXPECT_EQ(testing_support::exactMinMaxCoverage(room3, {9}), 14);
  // ... and never above the optimum from any start or pair of starts on that map.
  for (VertexId s1 : room3.vertices()) {
    EXPECT_LE(boundOf(room3, {s1}).value, testing_support::exactMinMaxCoverage(room3, {s1})) << s1;
    for (VertexId s2 : room3.vertices()) {
      if (s2 < s1) continue;
      EXPECT_LE(boundOf(room3, {s1, s2}).value, testing_support::exactMinMaxCoverage(room3, {s1, s2}))
          << s1 << " " << s2;
    }
  }
  // Start pairs (g'): a plus of arms of 2 cells round the start, one robot: each arm is a start pair (E = 2,
  // e = 1 beside its tip's pair, E = 1), so R = 4 + (4 - 1) = 7 and L >= 8 + 7 + 1 = 16, the optimum (four
  // out-and-back trips of 4), where (e) gives 8 + 4 + 1 -> 14; with 2 robots there the start's share is
  // 4 - 2 = 2: R = 6, L >= ceil(14 / 2) + 1 -> 8, the optimum.
  const NavigationGraph plus(gridFromRows({"##.##", "##.##", ".....", "##.##", "##.##"}));
  b = boundOf(plus, {12});
  EXPECT_EQ(b.dead_end, 14);
  EXPECT_EQ(b.cut_revisits, 7);
  EXPECT_EQ(b.value, 16);
  EXPECT_EQ(testing_support::exactMinMaxCoverage(plus, {12}), 16);
  b = boundOf(plus, {12, 12});
  EXPECT_EQ(b.cut_revisits, 6);
  EXPECT_EQ(b.value, 8);
  EXPECT_EQ(testing_support::exactMinMaxCoverage(plus, {12, 12}), 8);
  // The overload without a distance source gives the same parts.
  const CoverageLowerBound by_bfs = closedWalkLowerBound(rooms, {start});
  EXPECT_EQ(by_bfs.cut_revisits, 5);
  EXPECT_EQ(by_bfs.value, 16);
}

// The cut-vertex parts (g) and (h) against brute force: every connected map of 2x5, 3x3 and 4x3 cells (the
// 4x3 ones include 2x2 rooms behind one-cell doors and rings with corridors) with 3 or more free cells, 1, 2
// and 3 robots, every placement of the starts (multisets: robots may share a start). The bound never exceeds
// the optimum; (g) >= (e), (h) >= (f); the new bound is above the previous one on a counted share of the
// instances, and equal to the optimum on more of them than before.
TEST(LowerBound, CutVertexBoundNeverExceedsTheBruteForceOptimumAndIsTighterThanBefore) {
  long instances = 0;
  long raised = 0;            // value > previous
  long raised_by_reach = 0;   // reach_revisits > max(previous, cut_vertex)
  long raised_by_colour = 0;  // cut_colour > max(previous, cut_vertex)
  long raised_by_layers = 0;  // reach_layers > every other part
  long tight_before = 0;      // previous == optimum
  long tight_now = 0;         // value == optimum
  forEachConnectedMap({{5, 2}, {3, 3}, {4, 3}}, 3, [&](const NavigationGraph& graph, const std::string& which) {
    const std::vector<VertexId>& v = graph.vertices();
    const int n = static_cast<int>(v.size());
    std::vector<std::vector<int>> costs;
    for (VertexId s : v) costs.push_back(testing_support::exactClosedWalkCosts(graph, s));
    auto check = [&](const std::vector<int>& at, int optimum) {
      std::vector<VertexId> starts;
      for (int i : at) starts.push_back(v[i]);
      const CoverageLowerBound b = closedWalkLowerBound(graph, starts);
      std::string where = which + ", starts";
      for (int i : at) where += " " + std::to_string(i);
      ASSERT_LE(b.value, optimum) << where;
      ASSERT_EQ(b.value % 2, 0) << where;
      ASSERT_GE(b.cut_revisits, b.pendant_bridges) << where;
      ASSERT_GE(b.cut_vertex, b.dead_end) << where;
      ASSERT_GE(b.reach_revisits, b.reach) << where;
      ASSERT_GE(b.value, b.previous) << where;
      ASSERT_GE(b.cut_colour, b.colour) << where;
      ASSERT_TRUE(b.reach_layers == 0 || b.reach_layers >= b.previous) << where;
      ASSERT_EQ(b.reach_layers == 0, b.counting == 0) << where;  // 0 only when every vertex is a start
      ++instances;
      raised += b.value > b.previous ? 1 : 0;
      raised_by_reach += b.reach_revisits > std::max(b.previous, b.cut_vertex) ? 1 : 0;
      raised_by_colour += b.cut_colour > std::max(b.previous, b.cut_vertex) ? 1 : 0;
      raised_by_layers += b.reach_layers > std::max({b.previous, b.cut_vertex, b.cut_colour, b.reach_revisits}) ? 1 : 0;
      tight_before += b.previous == optimum ? 1 : 0;
      tight_now += b.value == optimum ? 1 : 0;
    };
    for (int a = 0; a < n; ++a) {
      check({a}, costs[a].back());
      for (int b = a; b < n; ++b) {
        const std::vector<int> pair = testing_support::exactCombineCosts(costs[a], costs[b]);
        check({a, b}, pair.back());
        for (int c = b; c < n; ++c) check({a, b, c}, testing_support::exactMinMaxOfFull(pair, costs[c]));
      }
    }
  });
  std::printf(
      "[          ] %ld instances: raised on %ld (by the reach with revisits on %ld, by the colours with "
      "revisits on %ld, by the layered reach on %ld); optimum met on %ld before, %ld now\n",
      instances, raised, raised_by_reach, raised_by_colour, raised_by_layers, tight_before, tight_now);
  EXPECT_GT(instances, 100000);
  EXPECT_GT(raised, instances / 50);
  EXPECT_GT(raised_by_reach, 0);
  EXPECT_GT(raised_by_colour, 0);
  EXPECT_GT(raised_by_layers, 0);
  EXPECT_GT(tight_now, tight_before + instances / 100);
}

}  // namespace
}  // namespace swarm_coverage
