#include "swarm_coverage/online/online_lower_bound.h"

#include <gtest/gtest.h>

#include "swarm_coverage/core/random_map.h"
#include "swarm_coverage/online/online_algorithm_factory.h"
#include "swarm_coverage/online/swarm_simulator.h"

namespace swarm_coverage {
namespace {

TEST(OnlineLowerBound, HandCheckedCorridorAndGrid) {
  const NavigationGraph corridor{GridMap(5, 1)};        // 0-1-2-3-4
  EXPECT_EQ(onlineLowerBound(corridor, {0}, 1), 4);     // visits: ceil(4/1) = 4; distance 4
  EXPECT_EQ(onlineLowerBound(corridor, {0, 4}, 1), 2);  // visits: ceil(3/2) = 2; vertex 2 at distance 2
  EXPECT_EQ(onlineLowerBound(corridor, {2, 2}, 1), 2);  // visits: ceil(3/2) = 2; distance 2
  EXPECT_EQ(onlineLowerBound(corridor, {0}, 2), 9);     // visits: ceil((10 - 1)/1)
  const NavigationGraph grid{GridMap(4, 4)};
  EXPECT_EQ(onlineLowerBound(grid, {0, 0}, 1), 7);          // ceil(14/2) = 7 > distance 6
  EXPECT_EQ(onlineLowerBound(grid, {0, 15, 3, 12}, 1), 3);  // ceil(12/4) = 3; farthest vertex (5 etc.) at 2
  EXPECT_THROW(onlineLowerBound(grid, {}, 1), std::invalid_argument);
  EXPECT_THROW(onlineLowerBound(grid, {16}, 1), std::invalid_argument);
  EXPECT_THROW(onlineLowerBound(grid, {0}, 0), std::invalid_argument);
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

TEST(OnlineLowerBound, NoSimulatedRunBeatsIt) {
  for (int omega = 0; omega <= 3; ++omega) {
    const NavigationGraph g(generateRandomMap(omega, 6, 6, 7));
    for (const std::string& name : onlineAlgorithmNames()) {
      const auto algorithm = makeOnlineAlgorithm(name, g);
      for (int robots : {1, 3}) {
        for (int c : {1, 2}) {
          SimulationOptions o;
          o.min_visits = c;
          const std::vector<VertexId> starts(robots, g.vertices()[0]);
          const SimulationResult r = simulateSwarm(*algorithm, starts, o);
          ASSERT_TRUE(r.complete);
          EXPECT_GE(computePathMetrics(r.paths).max_length, onlineLowerBound(g, starts, c)) << name;
        }
      }
    }
  }
}

}  // namespace
}  // namespace swarm_coverage
