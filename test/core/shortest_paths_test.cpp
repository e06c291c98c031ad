#include "swarm_coverage/core/shortest_paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

#include "core/path_checker.h"
#include "swarm_coverage/core/random_map.h"
#include "swarm_coverage/core/seeded_random.h"

namespace swarm_coverage {
namespace {

constexpr double kInf = FloydWarshall::kInfinity;

/// 5 columns x 3 rows, a wall in column 2 on rows 0 and 1:
///   . . # . .
///   . . # . .
///   . . . . .
GridMap detourMap() {
  GridMap map(5, 3);
  map.setBlocked(0, 2, true);
  map.setBlocked(1, 2, true);
  return map;
}

/// The same with the wall closed on row 2 too: two 2x3 halves.
GridMap splitMap() {
  GridMap map = detourMap();
  map.setBlocked(2, 2, true);
  return map;
}

TEST(BfsDistances, WallForcesDetour) {
  const NavigationGraph graph(detourMap());
  const ShortestPathTree tree = bfsTree(graph, 1);  // (0,1)
  // Hand-checked: (0,1) (1,1) (2,1) (2,2) (2,3) (1,3) (0,3).
  EXPECT_EQ(tree.distance[3], 6);
  EXPECT_EQ(tree.distance[0], 1);
  EXPECT_EQ(tree.distance[12], 3);            // (2,2)
  EXPECT_EQ(tree.distance[2], kUnreachable);  // blocked
  EXPECT_EQ(tree.distance[1], 0);
  EXPECT_EQ(tree.parent[1], -1);
  EXPECT_EQ(tree.pathTo(3), (std::vector<VertexId>{1, 6, 11, 12, 13, 8, 3}));
  EXPECT_EQ(tree.pathTo(1), (std::vector<VertexId>{1}));
  EXPECT_TRUE(tree.pathTo(2).empty());
  EXPECT_EQ(bfsDistances(graph, 1), tree.distance);
  EXPECT_THROW(tree.pathTo(15), std::out_of_range);
  EXPECT_THROW(bfsTree(graph, 2), std::invalid_argument);
  EXPECT_THROW(bfsDistances(graph, -1), std::invalid_argument);
}

TEST(BfsDistances, DisconnectedPartsAreUnreachable) {
  const NavigationGraph graph(splitMap());
  const ShortestPathTree tree = bfsTree(graph, 0);
  EXPECT_EQ(tree.distance[11], 3);  // (2,1): down 2, right 1
  EXPECT_EQ(tree.distance[3], kUnreachable);
  EXPECT_EQ(tree.distance[14], kUnreachable);
  EXPECT_EQ(tree.parent[14], -1);
  EXPECT_TRUE(tree.pathTo(14).empty());
}

TEST(FloydWarshall, WallForcesDetourAndPathsFollowParents) {
  const NavigationGraph graph(detourMap());
  const FloydWarshall fw(graph);
  EXPECT_EQ(fw.vertexCount(), 13);
  EXPECT_EQ(fw.distance(1, 3), 6.0);
  EXPECT_EQ(fw.distance(3, 1), 6.0);
  EXPECT_EQ(fw.distance(0, 14), 6.0);  // (0,0) -> (2,4): 2 down + 4 right
  EXPECT_EQ(fw.distance(6, 6), 0.0);
  EXPECT_TRUE(isShortestPath(graph, fw.path(1, 3), 1, 3, 6));
  EXPECT_TRUE(isShortestPath(graph, fw.path(3, 1), 3, 1, 6));
  // The parent of 3 on the way from 1 is the cell below it, (1,3) = 8.
  EXPECT_EQ(fw.parent(1, 3), 8);
  EXPECT_EQ(fw.parent(1, 1), -1);
  EXPECT_EQ(fw.parent(1, 0), 1);  // adjacent: p_ij = i
  EXPECT_EQ(fw.path(4, 4), (std::vector<VertexId>{4}));
  EXPECT_THROW(fw.distance(2, 0), std::invalid_argument);  // blocked
  EXPECT_THROW(fw.path(0, 15), std::invalid_argument);     // outside
}

TEST(FloydWarshall, DisconnectedPartsAreInfinitelyFar) {
  const NavigationGraph graph(splitMap());
  const FloydWarshall fw(graph);
  EXPECT_EQ(fw.distance(0, 4), kInf);
  EXPECT_FALSE(fw.reachable(0, 4));
  EXPECT_TRUE(fw.reachable(0, 11));
  EXPECT_EQ(fw.parent(0, 4), -1);
  EXPECT_TRUE(fw.path(0, 4).empty());
  EXPECT_TRUE(isShortestPath(graph, fw.path(3, 14), 3, 14, 3));
}

TEST(FloydWarshall, WeightedDirectedCostMatrix) {
  // 0 -> 1 costs 4 directly but 1 + 2.5 through 2; 1 -> 3 costs 0.5; nothing leads back to 0.
  const std::vector<std::vector<double>> costs = {
      {0, 4, 1, kInf}, {kInf, 0, kInf, 0.5}, {kInf, 2.5, 0, kInf}, {kInf, kInf, kInf, 0}};
  const FloydWarshall fw(costs);
  EXPECT_DOUBLE_EQ(fw.distance(0, 1), 3.5);
  EXPECT_DOUBLE_EQ(fw.distance(0, 3), 4.0);
  EXPECT_EQ(fw.path(0, 3), (std::vector<VertexId>{0, 2, 1, 3}));
  EXPECT_EQ(fw.parent(0, 1), 2);
  EXPECT_EQ(fw.distance(1, 0), kInf);
  EXPECT_TRUE(fw.path(3, 0).empty());

  const std::vector<std::vector<int>> int_costs = {{0, 4, 1, -1}, {-1, 0, -1, 1}, {-1, 2, 0, -1}, {-1, -1, -1, 0}};
  const FloydWarshall fw_int(int_costs);
  EXPECT_EQ(fw_int.distance(0, 3), 4.0);
  EXPECT_EQ(fw_int.path(0, 3), (std::vector<VertexId>{0, 2, 1, 3}));
  EXPECT_EQ(fw_int.distance(3, 2), kInf);

  // Zero-cost edges (a zero-cost cycle 0 -> 1 -> 2 -> 0 and 2 -> 3 costing 2): parents still form a chain.
  const FloydWarshall zero(
      std::vector<std::vector<double>>{{0, 0, kInf, kInf}, {kInf, 0, 0, kInf}, {0, kInf, 0, 2}, {kInf, kInf, kInf, 0}});
  EXPECT_EQ(zero.distance(0, 3), 2.0);
  EXPECT_EQ(zero.path(0, 3), (std::vector<VertexId>{0, 1, 2, 3}));
  EXPECT_EQ(zero.distance(2, 1), 0.0);
  EXPECT_EQ(zero.path(2, 1), (std::vector<VertexId>{2, 0, 1}));

  EXPECT_THROW(FloydWarshall(std::vector<std::vector<double>>{{0, -1}, {1, 0}}), std::invalid_argument);
  EXPECT_THROW(FloydWarshall(std::vector<std::vector<double>>{{0, std::nan("")}, {1, 0}}), std::invalid_argument);
  EXPECT_THROW(FloydWarshall(std::vector<std::vector<double>>{{0, 1}, {1}}), std::invalid_argument);
  EXPECT_THROW(fw.distance(0, 4), std::invalid_argument);
}

TEST(FloydWarshall, RefusesLargeGraphs) {
  const NavigationGraph large{GridMap(71, 71)};  // 5041 free vertices
  try {
    const FloydWarshall fw(large);
    FAIL() << "5041 vertices accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("5041"), std::string::npos) << e.what();
  }
  EXPECT_THROW(allPairsDistances(large), std::invalid_argument);
}

/// Algorithm 7 exactly as printed: loops nested i, j, k (k innermost), on a unit-cost undirected edge list.
std::vector<std::vector<double>> printedOrderFloydWarshall(int n, const std::vector<std::pair<int, int>>& edges) {
  std::vector<std::vector<double>> d(n, std::vector<double>(n, kInf));
  for (int i = 0; i < n; ++i) d[i][i] = 0;
  for (const auto& e : edges) d[e.first][e.second] = d[e.second][e.first] = 1;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        if (d[i][k] + d[k][j] < d[i][j]) d[i][j] = d[i][k] + d[k][j];
      }
    }
  }
  return d;
}

std::vector<std::vector<double>> unitCosts(int n, const std::vector<std::pair<int, int>>& edges) {
  std::vector<std::vector<double>> c(n, std::vector<double>(n, kInf));
  for (const auto& e : edges) c[e.first][e.second] = c[e.second][e.first] = 1;
  return c;
}

TEST(FloydWarshall, PrintedLoopOrderIsWrong) {
  // Edges 0-2, 0-4, 1-2, 2-4, 3-4: the shortest 1 -> 3 path is 1-2-4-3 (3 moves). The printed order fixes
  // d_13 while d_23 is still infinite and only finds 1-2-0-4-3 (4 moves).
  const std::vector<std::pair<int, int>> edges = {{0, 2}, {0, 4}, {1, 2}, {2, 4}, {3, 4}};
  const auto printed = printedOrderFloydWarshall(5, edges);
  EXPECT_EQ(printed[1][3], 4.0);
  const FloydWarshall fw(unitCosts(5, edges));
  EXPECT_EQ(fw.distance(1, 3), 3.0);
  EXPECT_EQ(fw.path(1, 3), (std::vector<VertexId>{1, 2, 4, 3}));

  // On the path 0-1-3-2 the printed order never connects 0 and 2 at all.
  const std::vector<std::pair<int, int>> chain = {{0, 1}, {1, 3}, {3, 2}};
  EXPECT_EQ(printedOrderFloydWarshall(4, chain)[0][2], kInf);
  EXPECT_EQ(FloydWarshall(unitCosts(4, chain)).distance(0, 2), 3.0);
}

/// A random map that may be disconnected: each cell blocked with probability ~fraction.
GridMap randomFill(int width, int height, double fraction, SeededRandom& rng) {
  GridMap map(width, height);
  for (VertexId v = 0; v < map.cellCount(); ++v) {
    if (rng.bernoulli(fraction)) map.setBlocked(v, true);
  }
  return map;
}

std::vector<GridMap> agreementMaps() {
  std::vector<GridMap> maps;
  const int sizes[] = {4, 5, 6, 8, 10, 12};
  std::uint64_t seed = 100;
  for (int omega = 0; omega <= 3; ++omega) {
    for (int size : sizes) {
      for (int k = 0; k < 4; ++k) maps.push_back(generateRandomMap(omega, size, std::max(4, size - (k % 2)), seed++));
    }
  }
  SeededRandom rng(7);
  for (int k = 0; k < 20; ++k) maps.push_back(randomFill(4 + k % 9, 12 - k % 7, 0.35, rng));
  return maps;
}

TEST(ShortestPaths, FloydWarshallBfsAndOracleAgreeOnRandomMaps) {
  const std::vector<GridMap> maps = agreementMaps();
  ASSERT_GE(maps.size(), 100u);
  int disconnected_pairs = 0;
  for (std::size_t m = 0; m < maps.size(); ++m) {
    SCOPED_TRACE("map " + std::to_string(m));
    const NavigationGraph graph(maps[m]);
    const FloydWarshall fw(graph);
    DistanceOracle oracle = DistanceOracle::withRowCapacity(graph, 3);
    const std::vector<std::vector<int>> all = allPairsDistances(graph);
    const std::vector<VertexId>& vs = graph.vertices();
    for (std::size_t i = 0; i < vs.size(); ++i) {
      const ShortestPathTree tree = bfsTree(graph, vs[i]);
      for (std::size_t j = 0; j < vs.size(); ++j) {
        const int d = tree.distance[vs[j]];
        ASSERT_EQ(all[i][j], d);
        ASSERT_EQ(oracle.distance(vs[i], vs[j]), d);
        if (d == kUnreachable) {
          ++disconnected_pairs;
          ASSERT_EQ(fw.distance(vs[i], vs[j]), kInf);
          ASSERT_TRUE(fw.path(vs[i], vs[j]).empty());
          continue;
        }
        ASSERT_EQ(fw.distance(vs[i], vs[j]), d);
        ASSERT_TRUE(isShortestPath(graph, fw.path(vs[i], vs[j]), vs[i], vs[j], d));
        ASSERT_TRUE(isShortestPath(graph, tree.pathTo(vs[j]), vs[i], vs[j], d));
      }
      // Oracle paths on a sample (they cost one BFS row each with this small cache).
      const VertexId far = vs[(i * 7) % vs.size()];
      const int d = tree.distance[far];
      if (d != kUnreachable) {
        ASSERT_TRUE(isShortestPath(graph, oracle.path(vs[i], far), vs[i], far, d));
      }
    }
    ASSERT_LE(oracle.cachedRows(), 3u);
  }
  EXPECT_GT(disconnected_pairs, 0);  // the random fills exercise unreachable pairs
}

TEST(DistanceOracle, LruEvictsTheLeastRecentlyUsedRow) {
  const NavigationGraph graph{GridMap(6, 6)};
  DistanceOracle oracle = DistanceOracle::withRowCapacity(graph, 2);
  EXPECT_EQ(oracle.rowCapacity(), 2u);
  const VertexId a = 0, b = 7, c = 14, z = 35;  // z is never a row source below
  EXPECT_EQ(oracle.distance(a, z), 10);
  EXPECT_EQ(oracle.distance(b, z), 8);
  EXPECT_EQ(oracle.rowsComputed(), 2u);
  EXPECT_EQ(oracle.distance(a, z), 10);  // hit; b is now the least recently used
  EXPECT_EQ(oracle.cacheHits(), 1u);
  EXPECT_EQ(oracle.distance(c, z), 6);  // evicts b
  EXPECT_EQ(oracle.rowsComputed(), 3u);
  EXPECT_EQ(oracle.cachedRows(), 2u);
  EXPECT_EQ(oracle.distance(z, a), 10);  // row of a still cached (the graph is undirected)
  EXPECT_EQ(oracle.cacheHits(), 2u);
  EXPECT_EQ(oracle.distance(b, z), 8);  // b was evicted: recomputed, evicting c
  EXPECT_EQ(oracle.rowsComputed(), 4u);
  EXPECT_EQ(oracle.distance(c, z), 6);
  EXPECT_EQ(oracle.rowsComputed(), 5u);
  EXPECT_EQ(oracle.distance(a, a), 0);  // needs no row
  EXPECT_EQ(oracle.rowsComputed(), 5u);
  EXPECT_EQ(oracle.cachedRows(), 2u);
  EXPECT_THROW(oracle.distance(a, 36), std::invalid_argument);
  EXPECT_THROW(DistanceOracle::withRowCapacity(graph, 0), std::invalid_argument);
}

TEST(DistanceOracle, ByteBudgetSetsRowCapacity) {
  const NavigationGraph graph(detourMap());  // 13 vertices
  EXPECT_EQ(DistanceOracle(graph).bytesPerRow(), 13 * sizeof(std::int32_t));
  EXPECT_EQ(DistanceOracle(graph, 3 * 13 * sizeof(std::int32_t)).rowCapacity(), 3u);
  EXPECT_EQ(DistanceOracle(graph, 0).rowCapacity(), 1u);  // always at least one row
  EXPECT_EQ(DistanceOracle(graph).rowCapacity(), DistanceOracle::kDefaultCacheBytes / (13 * sizeof(std::int32_t)));
  DistanceOracle oracle(graph);
  EXPECT_EQ(oracle.distance(1, 3), 6);
  EXPECT_TRUE(isShortestPath(graph, oracle.path(1, 3), 1, 3, 6));
  EXPECT_EQ(oracle.path(5, 5), (std::vector<VertexId>{5}));
  EXPECT_EQ(oracle.distancesFrom(1), bfsDistances(graph, 1));
  EXPECT_THROW(oracle.distancesFrom(2), std::invalid_argument);
  const NavigationGraph split(splitMap());
  DistanceOracle split_oracle(split);
  EXPECT_EQ(split_oracle.distancesFrom(4), bfsDistances(split, 4));
  EXPECT_EQ(split_oracle.distance(0, 4), kUnreachable);
  EXPECT_TRUE(split_oracle.path(0, 4).empty());
}

TEST(DistanceOracle, SameAnswersWithCapacityOneAndLarge) {
  const NavigationGraph graph(generateRandomMap(3, 12, 10, 5));
  DistanceOracle tiny = DistanceOracle::withRowCapacity(graph, 1);
  DistanceOracle big = DistanceOracle::withRowCapacity(graph, 1000);
  SeededRandom rng(11);
  const std::vector<VertexId>& vs = graph.vertices();
  for (int k = 0; k < 500; ++k) {
    const VertexId u = vs[rng.below(static_cast<std::uint32_t>(vs.size()))];
    const VertexId v = vs[rng.below(static_cast<std::uint32_t>(vs.size()))];
    ASSERT_EQ(tiny.distance(u, v), big.distance(u, v));
    ASSERT_EQ(tiny.path(u, v), big.path(u, v));
    ASSERT_EQ(tiny.cachedRows(), 1u);
  }
  EXPECT_LE(big.cachedRows(), vs.size());
  EXPECT_GT(tiny.rowsComputed(), big.rowsComputed());
  EXPECT_GT(big.cacheHits(), 0u);
}

TEST(DistanceOracle, LargeMapWithSmallCache) {
  const NavigationGraph graph(generateRandomMap(3, 256, 256, 2026, 0.3));
  ASSERT_GT(graph.vertexCount(), 40000);
  DistanceOracle oracle = DistanceOracle::withRowCapacity(graph, 8);
  SeededRandom rng(3);
  const std::vector<VertexId>& vs = graph.vertices();
  for (int k = 0; k < 40; ++k) {
    const VertexId u = vs[rng.below(static_cast<std::uint32_t>(vs.size()))];
    const VertexId v = vs[rng.below(static_cast<std::uint32_t>(vs.size()))];
    const VertexId w = vs[rng.below(static_cast<std::uint32_t>(vs.size()))];
    const int uv = oracle.distance(u, v);
    ASSERT_GE(uv, 0);  // one connected component
    ASSERT_EQ(oracle.distance(v, u), uv);
    ASSERT_LE(oracle.distance(u, w), uv + oracle.distance(v, w));
    ASSERT_EQ(bfsDistances(graph, u)[v], uv);
    if (k % 8 == 0) {
      ASSERT_TRUE(isShortestPath(graph, oracle.path(u, v), u, v, uv));
    }
    ASSERT_LE(oracle.cachedRows(), 8u);
  }
  EXPECT_GT(oracle.rowsComputed(), 8u);  // rows were evicted and recomputed
}

}  // namespace
}  // namespace swarm_coverage
