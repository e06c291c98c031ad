#include "swarm_coverage/core/random_map.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {
namespace {

/// Builds a map from rows of '.' (free) and '#' (blocked).
GridMap parse(const std::vector<std::string>& rows) {
  GridMap map(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()));
  for (int r = 0; r < map.height(); ++r) {
    for (int c = 0; c < map.width(); ++c) map.setBlocked(r, c, rows[r][c] == '#');
  }
  return map;
}

std::string show(const GridMap& map) {
  std::string s;
  for (int r = 0; r < map.height(); ++r) {
    for (int c = 0; c < map.width(); ++c) s += map.isBlocked(r, c) ? '#' : '.';
    s += '\n';
  }
  return s;
}

TEST(InternalHoles, HandMadeMaps) {
  EXPECT_FALSE(hasInternalHoles(GridMap(5, 5)));
  const GridMap centre = parse({".....", ".....", "..#..", ".....", "....."});
  EXPECT_TRUE(hasInternalHoles(centre));
  EXPECT_EQ(countInternalHoles(centre), 1);
  // Touching the border, also only diagonally (8-connectivity of obstacles): no hole.
  EXPECT_FALSE(hasInternalHoles(parse({"#....", ".....", ".....", ".....", "....."})));
  EXPECT_FALSE(hasInternalHoles(parse({".....", "...#.", "....#", ".....", "....."})));
  EXPECT_FALSE(hasInternalHoles(parse({"..#..", "..#..", "..#..", ".....", "....."})));
  // Two holes, one diagonal pair counting as one component.
  const GridMap two = parse({"......", ".#....", "..#...", "......", "...#..", "......"});
  EXPECT_EQ(countInternalHoles(two), 2);
  // A blocked ring around a free cell touches the border? No: it is one internal component.
  EXPECT_EQ(countInternalHoles(parse({".....", ".###.", ".#.#.", ".###.", "....."})), 1);
}

TEST(OmegaOf, HandMadeMaps) {
  EXPECT_EQ(omegaOf(GridMap(4, 4)), 0);
  EXPECT_EQ(omegaOf(parse({"#...", "....", "....", "...."})), 1);                // corner cut, no hole
  EXPECT_EQ(omegaOf(parse({"....", ".#..", "....", "...."})), 2);                // hole, min degree 2
  EXPECT_EQ(omegaOf(parse({"...#", ".#..", "...#", "...."})), 3);                // hole and dead end (1,3)
  EXPECT_EQ(omegaOf(parse({".#..", "....", "....", "...."})), -1);               // dead end (0,0), no hole
  EXPECT_EQ(omegaOf(parse({"..#.", "..#.", "..#.", "..#."})), -1);               // two components
  EXPECT_EQ(omegaOf(parse({"....", ".##.", ".#..", "...."})), 2);                // L-shaped hole, min degree 2
  EXPECT_EQ(omegaOf(GridMap(4, 4, true)), -1);                                   // no free cell
  EXPECT_EQ(omegaOf(parse({".....", ".###.", ".#.#.", ".###.", "....."})), -1);  // enclosed free cell
}

/// Checks the promised properties directly (not through omegaOf).
testing::AssertionResult hasOmegaProperties(const GridMap& map, int omega) {
  const NavigationGraph graph(map);
  if (graph.components().count() != 1) {
    return testing::AssertionFailure() << graph.components().count() << " free components in\n" << show(map);
  }
  const bool obstacles = map.freeCount() < map.cellCount();
  if (obstacles != (omega > 0)) return testing::AssertionFailure() << "obstacles: " << obstacles << "\n" << show(map);
  if (omega > 0 && hasInternalHoles(map) != (omega >= 2)) {
    return testing::AssertionFailure() << "internal holes: " << hasInternalHoles(map) << "\n" << show(map);
  }
  const int delta = omega == 3 ? 1 : 2;
  if (graph.minDegree() != delta) {
    return testing::AssertionFailure() << "min degree " << graph.minDegree() << " != " << delta << "\n" << show(map);
  }
  return testing::AssertionSuccess();
}

TEST(GenerateRandomMap, EveryOmegaAndSizeHasThePromisedProperties) {
  const int sizes[] = {4, 6, 8, 20};
  for (int omega = 0; omega <= 3; ++omega) {
    for (int size : sizes) {
      for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const GridMap map = generateRandomMap(omega, size, size, seed);
        ASSERT_EQ(map.width(), size);
        ASSERT_EQ(map.height(), size);
        ASSERT_TRUE(hasOmegaProperties(map, omega)) << "omega " << omega << " size " << size << " seed " << seed;
        ASSERT_EQ(omegaOf(map), omega);
      }
    }
  }
}

TEST(GenerateRandomMap, RectangularAndLargerMaps) {
  for (int omega = 0; omega <= 3; ++omega) {
    EXPECT_TRUE(hasOmegaProperties(generateRandomMap(omega, 64, 64, 9), omega)) << omega;
    EXPECT_TRUE(hasOmegaProperties(generateRandomMap(omega, 4, 9, 9), omega)) << omega;
    EXPECT_TRUE(hasOmegaProperties(generateRandomMap(omega, 15, 5, 9, 0.4), omega)) << omega;
  }
}

TEST(GenerateRandomMap, SameSeedSameMapDifferentSeedsDifferentMaps) {
  for (int omega = 1; omega <= 3; ++omega) {
    EXPECT_EQ(generateRandomMap(omega, 8, 8, 77), generateRandomMap(omega, 8, 8, 77));
    std::set<std::vector<std::uint8_t>> distinct;
    for (std::uint64_t seed = 0; seed < 20; ++seed) distinct.insert(generateRandomMap(omega, 8, 8, seed).cells());
    EXPECT_GE(distinct.size(), 18u) << "omega " << omega;
  }
  EXPECT_NE(generateRandomMap(2, 8, 8, 1), generateRandomMap(3, 8, 8, 1));
}

TEST(GenerateRandomMap, ReachesTheObstacleFractionOnMediumMaps) {
  for (int omega = 1; omega <= 3; ++omega) {
    for (double fraction : {0.1, 0.25}) {
      double blocked = 0;
      for (std::uint64_t seed = 0; seed < 10; ++seed) {
        const GridMap map = generateRandomMap(omega, 20, 20, seed, fraction);
        blocked += 1.0 - static_cast<double>(map.freeCount()) / map.cellCount();
      }
      // round(fraction * 400) cells, one more for the omega-3 dead end when none appeared.
      EXPECT_NEAR(blocked / 10, fraction, 0.01) << "omega " << omega << " fraction " << fraction;
    }
  }
  // Fraction 0 still gives the one obstacle the class needs.
  EXPECT_EQ(generateRandomMap(1, 6, 6, 3, 0.0).freeCount(), 35);
  EXPECT_EQ(generateRandomMap(2, 6, 6, 3, 0.0).freeCount(), 35);
  EXPECT_EQ(omegaOf(generateRandomMap(3, 6, 6, 3, 0.0)), 3);
}

TEST(GenerateRandomMap, RejectsBadArguments) {
  EXPECT_THROW(generateRandomMap(4, 8, 8, 1), std::invalid_argument);
  EXPECT_THROW(generateRandomMap(-1, 8, 8, 1), std::invalid_argument);
  EXPECT_THROW(generateRandomMap(1, 3, 8, 1), std::invalid_argument);
  EXPECT_THROW(generateRandomMap(1, 8, 3, 1), std::invalid_argument);
  EXPECT_THROW(generateRandomMap(1, 8, 8, 1, 1.0), std::invalid_argument);
  EXPECT_THROW(generateRandomMap(1, 8, 8, 1, -0.1), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
