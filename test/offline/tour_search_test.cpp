#include "swarm_coverage/offline/tour_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "offline/plan_checker.h"
#include "swarm_coverage/offline/vrp_greedy.h"

namespace swarm_coverage {
namespace {

using testing_support::gridFromRows;
using testing_support::isValidClosedCoverage;

std::set<VertexId> vertexSet(const Path& tour) { return std::set<VertexId>(tour.begin(), tour.end()); }

/// All vertices of `graph` in increasing id order, closed at the first (row by row: long jumps at row ends).
Path rowMajorTour(const NavigationGraph& graph) {
  Path tour = graph.vertices();
  tour.push_back(tour.front());
  return tour;
}

TEST(ImproveSingleTour, DescentUntanglesACrossedCorridorTour) {
  // A 1x6 corridor visited 0 -> 3 -> 1 -> 4 -> 2 -> 5 -> 0 (length 3+2+3+2+3+5 = 18); every closed walk over
  // the corridor goes to the far end and back, 10 moves, and 0 1 2 3 4 5 0 has that length.
  const NavigationGraph graph(gridFromRows({"......"}));
  const AllPairsPaths d(graph);
  Path tour = {0, 3, 1, 4, 2, 5, 0};
  const TourSearchStats stats = improveSingleTour(&tour, d);  // default: descent only
  EXPECT_EQ(stats.initial_length, 18);
  EXPECT_EQ(stats.final_length, 10);
  EXPECT_EQ(stats.kicks, 0);
  EXPECT_GT(stats.moves, 0);
  EXPECT_EQ(tourLength(tour, d), 10);
  EXPECT_EQ(tour.front(), 0);
  EXPECT_EQ(tour.back(), 0);
  EXPECT_TRUE(isValidClosedCoverage(graph, {0}, {expandTour(tour, d)}));
}

TEST(ImproveSingleTour, KicksFindAHamiltonianCycleOfASmallRoom) {
  // A free 6x6 room has a Hamiltonian cycle (36 moves), and 36 is also the least any closed walk over 36 cells
  // needs. The row-by-row tour costs 6 x 5 moves along the rows, 5 x 6 from each row's end to the next row's
  // start and 10 back: 70. Every seed must reach the cycle within the kick cap.
  const NavigationGraph graph(GridMap(6, 6));
  const AllPairsPaths d(graph);
  for (std::uint32_t seed : {1u, 2u, 3u, 4u, 5u}) {
    Path tour = rowMajorTour(graph);
    const long before = tourLength(tour, d);
    TourSearchOptions options;
    options.time_limit_s = 60.0;  // not reached: the cap ends the search
    options.max_kicks = 3000;
    options.seed = seed;
    const TourSearchStats stats = improveSingleTour(&tour, d, options);
    EXPECT_EQ(stats.initial_length, before);
    EXPECT_EQ(before, 70);
    EXPECT_EQ(stats.kicks, 3000) << "seed " << seed;
    EXPECT_EQ(stats.final_length, 36) << "seed " << seed;
    EXPECT_EQ(tourLength(tour, d), 36) << "seed " << seed;
    EXPECT_EQ(tour.front(), 0);
    EXPECT_EQ(tour.back(), 0);
    EXPECT_EQ(vertexSet(tour), vertexSet(graph.vertices()));
    EXPECT_EQ(tour.size(), 37u);  // each vertex once, the start twice
  }
}

TEST(ImproveSingleTour, NeverLongerKeepsTheVertexSetAndIsDeterministicForASeed) {
  // An irregular room with a dead end and a pillar, start in the middle; the result must not be longer, must
  // visit the same vertices, keep the start first and last, and repeat exactly for the same seed and cap.
  const NavigationGraph graph(gridFromRows({
      "........#..",
      ".##.....#..",
      "..#..##....",
      "...........",
      "####.#.###.",
      "...........",
  }));
  const AllPairsPaths d(graph);
  const VertexId start = 3 * 11 + 5;
  Path initial{start};
  for (VertexId v : graph.vertices()) {
    if (v != start) initial.push_back(v);
  }
  initial.push_back(start);
  initial.insert(initial.begin() + 5, initial[9]);  // a repeated visit: dropped, never longer
  Path first = initial;
  Path second = initial;
  TourSearchOptions options;
  options.time_limit_s = 60.0;
  options.max_kicks = 500;
  options.seed = 7;
  const TourSearchStats a = improveSingleTour(&first, d, options);
  const TourSearchStats b = improveSingleTour(&second, d, options);
  EXPECT_EQ(first, second);
  EXPECT_EQ(a.final_length, b.final_length);
  Path first_visits;  // the repeated visit dropped: the later one
  for (std::size_t k = 0; k + 1 < initial.size(); ++k) {
    if (std::find(first_visits.begin(), first_visits.end(), initial[k]) == first_visits.end()) {
      first_visits.push_back(initial[k]);
    }
  }
  first_visits.push_back(start);
  EXPECT_EQ(a.initial_length, tourLength(first_visits, d));
  EXPECT_LE(a.final_length, a.initial_length);
  EXPECT_EQ(a.final_length, tourLength(first, d));
  EXPECT_GE(a.final_length, static_cast<long>(graph.vertexCount()));  // each vertex needs its own move
  EXPECT_EQ(a.final_length % 2, 0);                                   // closed walks on a grid are even
  EXPECT_EQ(first.front(), start);
  EXPECT_EQ(first.back(), start);
  EXPECT_EQ(first.size(), graph.vertices().size() + 1);
  EXPECT_EQ(vertexSet(first), vertexSet(graph.vertices()));
  EXPECT_TRUE(isValidClosedCoverage(graph, {start}, {expandTour(first, d)}));
  options.seed = 8;
  Path other = initial;
  EXPECT_LE(improveSingleTour(&other, d, options).final_length, a.initial_length);
}

TEST(ImproveSingleTour, TinyToursAreLeftAlone) {
  const NavigationGraph graph(gridFromRows({"..."}));
  const AllPairsPaths d(graph);
  Path single = {1, 1};
  EXPECT_EQ(improveSingleTour(&single, d).final_length, 0);
  EXPECT_EQ(single, Path({1, 1}));
  Path three = {1, 0, 2, 1};
  EXPECT_EQ(improveSingleTour(&three, d).final_length, 4);
  EXPECT_EQ(vertexSet(three), vertexSet({0, 1, 2}));
}

TEST(ImproveSingleTour, RejectsBrokenTours) {
  const NavigationGraph graph(gridFromRows({"..#.."}));
  const AllPairsPaths d(graph);
  Path empty;
  EXPECT_THROW(improveSingleTour(&empty, d), std::invalid_argument);
  Path open = {0, 1};
  EXPECT_THROW(improveSingleTour(&open, d), std::invalid_argument);
  Path blocked = {0, 2, 0};
  EXPECT_THROW(improveSingleTour(&blocked, d), std::invalid_argument);
  Path disconnected = {0, 3, 0};
  EXPECT_THROW(improveSingleTour(&disconnected, d), std::invalid_argument);
  EXPECT_THROW(improveSingleTour(nullptr, d), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
