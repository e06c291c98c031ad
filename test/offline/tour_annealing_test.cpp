#include "swarm_coverage/offline/tour_annealing.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "offline/capped_move_checker.h"
#include "offline/plan_checker.h"
#include "swarm_coverage/offline/local_search.h"
#include "swarm_coverage/offline/offline_plan.h"

namespace swarm_coverage {
namespace {

using testing_support::CappedMove;
using testing_support::expectCoverageKeptMonotoneAndReproducible;
using testing_support::gridFromRows;
using testing_support::isValidClosedCoverage;

TEST(AnnealTours, GoesOnWhereNoLeximaxMoveShortensThePlan) {
  // The corridor of ResplitChainsFromLongest.PassesWorkAlongAChainOfTours: starts at 0, 7 and 14, tours of 12, 10 and
  // 2. No transfer shortens it (robot 1 would get as long); the annealing passes cells on through sideways moves and
  // reaches the optimum 8, 8, 8 (each robot 5 cells of 15).
  const NavigationGraph graph(gridFromRows({"..............."}));
  const AllPairsPaths d(graph);
  const std::vector<Path> given = {{0, 1, 2, 3, 4, 5, 6, 0}, {7, 8, 9, 10, 11, 12, 7}, {14, 13, 14}};
  std::vector<Path> transferred = given;
  ASSERT_EQ(transferFromLongest(&transferred, d, 200, Deadline::after(60.0), 3), 0);
  std::vector<Path> tours = given;
  TourAnnealingOptions options;
  options.max_proposals = 5000;
  options.target = 8;
  const TourAnnealingStats stats = annealTours(&tours, d, options);
  EXPECT_EQ(stats.initial_max, 12);
  EXPECT_EQ(stats.final_max, 8);
  EXPECT_GE(stats.new_longest, 2);  // 12 -> 10 -> 8
  EXPECT_LT(stats.proposals, 5000) << "stops at the target";
  for (const Path& t : tours) EXPECT_EQ(tourLength(t, d), 8);
  EXPECT_EQ(tours[0].front(), 0);
  EXPECT_EQ(tours[1].front(), 7);
  EXPECT_EQ(tours[2].front(), 14);
  std::vector<Path> walks;
  for (const Path& t : tours) walks.push_back(expandTour(t, d));
  EXPECT_TRUE(isValidClosedCoverage(graph, {0, 7, 14}, walks));
}

TEST(AnnealTours, ChangesNothingWithoutProposalsOrWhenNothingIsBetter) {
  const NavigationGraph graph(gridFromRows({"..............."}));
  const AllPairsPaths d(graph);
  const std::vector<Path> given = {{0, 1, 2, 3, 4, 5, 6, 0}, {7, 8, 9, 10, 11, 12, 7}, {14, 13, 14}};
  std::vector<Path> tours = given;
  TourAnnealingOptions options;
  options.max_proposals = 0;
  EXPECT_EQ(annealTours(&tours, d, options).final_max, 12);
  EXPECT_EQ(tours, given);
  // A passed deadline stops it before the first proposal.
  options.max_proposals = 1000;
  EXPECT_EQ(annealTours(&tours, d, options, Deadline::after(-1.0)).proposals, 0);
  EXPECT_EQ(tours, given);
  // One robot: nothing to divide.
  std::vector<Path> alone = {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 0}};
  const std::vector<Path> alone_given = alone;
  EXPECT_EQ(annealTours(&alone, d, options).proposals, 0);
  EXPECT_EQ(alone, alone_given);
}

TEST(AnnealTours, KeepsCoverageNeverLengthensAndIsReproducible) {
  const std::vector<GridMap> maps = {
      gridFromRows({".....#..", ".##.....", "..#.###.", "........", "###.#...", "....#.#."}),
      gridFromRows({"..........", ".########.", "..........", "########..", ".........."}),
      gridFromRows(
          {"...#...#...", "...........", "...#...#...", "##.###.##.#", "...#...#...", "...........", "...#...#..."}),
  };
  // Caps of up to 3000 proposals, with a restart from the best plan every 500.
  const CappedMove anneal = [](std::vector<Path>* tours, const AllPairsPaths& d, long cap) {
    TourAnnealingOptions options;
    options.max_proposals = cap;
    options.proposals_per_cycle = 500;
    annealTours(tours, d, options, Deadline::after(60.0));
  };
  expectCoverageKeptMonotoneAndReproducible(maps, anneal, {0, 10, 100, 1000, 3000});
}

TEST(AnnealTours, RejectsOpenTours) {
  const NavigationGraph graph(gridFromRows({"..."}));
  const AllPairsPaths d(graph);
  std::vector<Path> tours = {{0, 1}, {2, 2}};
  EXPECT_THROW(annealTours(&tours, d, TourAnnealingOptions()), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
