// Huge time limits must mean "search until converged", not "no search" (review item 12: the nanosecond
// deadline overflowed). Kept apart from local_search_test.cpp, which another change owns.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "offline/plan_checker.h"
#include "swarm_coverage/offline/local_search.h"

namespace swarm_coverage {
namespace {

using testing_support::gridFromRows;

TEST(LocalSearchDeadline, HugeTimeLimitsSaturateInsteadOfOverflowing) {
  // The crossed 1x6 corridor tour of local_search_test.cpp: 18 moves, untangled to 10.
  const NavigationGraph graph(gridFromRows({"......"}));
  const AllPairsPaths d(graph);
  for (double limit : {1e10, 1e12, 1e300, std::numeric_limits<double>::infinity()}) {
    std::vector<Path> tours = {{0, 3, 1, 4, 2, 5, 0}};
    LocalSearchOptions options;
    options.perturb = false;
    options.time_limit_s = limit;
    const LocalSearchStats stats = improveTours(&tours, d, options);
    EXPECT_TRUE(stats.converged) << "time limit " << limit << " s";
    EXPECT_EQ(stats.final_max, 10) << "time limit " << limit << " s";
  }
}

TEST(LocalSearchDeadline, HugeTimeLimitWithRoundCapStillEnds) {
  const NavigationGraph graph(gridFromRows({"......"}));
  const AllPairsPaths d(graph);
  std::vector<Path> tours = {{0, 3, 1, 4, 2, 5, 0}};
  LocalSearchOptions options;
  options.time_limit_s = 1e300;
  options.max_rounds = 3;
  const LocalSearchStats stats = improveTours(&tours, d, options);
  EXPECT_TRUE(stats.converged);
  EXPECT_EQ(stats.final_max, 10);
}

TEST(LocalSearchDeadline, ZeroNegativeAndNanLimitsStopAtTheFirstCheck) {
  // 0, a negative or a NaN budget is used up at once: the search stops at its first check, before converging.
  const NavigationGraph graph(gridFromRows({"......"}));
  const AllPairsPaths d(graph);
  for (double limit : {0.0, -5.0, std::numeric_limits<double>::quiet_NaN()}) {
    std::vector<Path> tours = {{0, 3, 1, 4, 2, 5, 0}};
    LocalSearchOptions options;
    options.perturb = false;
    options.time_limit_s = limit;
    const LocalSearchStats stats = improveTours(&tours, d, options);
    EXPECT_FALSE(stats.converged) << "time limit " << limit;
  }
}

}  // namespace
}  // namespace swarm_coverage
