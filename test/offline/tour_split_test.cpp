#include "swarm_coverage/offline/tour_split.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <random>
#include <stdexcept>

#include "offline/plan_checker.h"
#include "swarm_coverage/offline/vrp_greedy.h"

namespace swarm_coverage {
namespace {

using testing_support::gridFromRows;

long longest(const std::vector<Path>& tours, const ShortestPathSource& d) {
  long best = 0;
  for (const Path& t : tours) best = std::max(best, tourLength(t, d));
  return best;
}

/// Length of the closed tour start, inner[i..j-1], start (0 when empty).
long piece(const Path& inner, std::size_t i, std::size_t j, VertexId start, const ShortestPathSource& d) {
  if (i == j) return 0;
  long length = d.distance(start, inner[i]) + d.distance(inner[j - 1], start);
  for (std::size_t q = i + 1; q < j; ++q) length += d.distance(inner[q - 1], inner[q]);
  return length;
}

TEST(TourSplit, CutsAPlusIntoItsArms) {
  // A plus: 1 above, 3 4 5 across, 7 below; start at the centre 4. Giant tour 4 1 5 7 3 4 (length 8).
  const NavigationGraph graph(gridFromRows({"#.#", "...", "#.#"}));
  const AllPairsPaths d(graph);
  const Path giant = {4, 1, 5, 7, 3, 4};
  const std::vector<Path> two = splitClosedTour(giant, 2, d);
  // Cuts after 1 (2 and 6), after 5 (4 and 4), after 7 (6 and 2): the middle one is the optimum.
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0], (Path{4, 1, 5, 4}));
  EXPECT_EQ(two[1], (Path{4, 7, 3, 4}));
  const std::vector<Path> four = splitClosedTour(giant, 4, d);
  ASSERT_EQ(four.size(), 4u);
  for (const Path& t : four) EXPECT_EQ(tourLength(t, d), 2);
  const std::vector<Path> one = splitClosedTour(giant, 1, d);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0], giant);
}

TEST(TourSplit, UnusedRobotsStayAtTheStart) {
  const NavigationGraph graph(gridFromRows({"..."}));
  const AllPairsPaths d(graph);
  // Three robots, two vertices: 0 2 0 alone is as long as 0 1 2 0 (4), so one piece holds both vertices and
  // the robots left over get {0, 0}.
  const std::vector<Path> tours = splitClosedTour({0, 1, 2, 0}, 3, d);
  ASSERT_EQ(tours.size(), 3u);
  EXPECT_EQ(longest(tours, d), 4);
  int empty = 0;
  for (const Path& t : tours) {
    EXPECT_EQ(t.front(), 0);
    EXPECT_EQ(t.back(), 0);
    if (t.size() == 2) ++empty;
  }
  EXPECT_GE(empty, 1);
  EXPECT_EQ(splitClosedTour({0, 0}, 2, d), (std::vector<Path>{{0, 0}, {0, 0}}));
}

TEST(TourSplit, MatchesExhaustiveCutsOnRandomOrders) {
  const NavigationGraph graph(gridFromRows({".....", ".#.#.", ".....", "..#.."}));
  const AllPairsPaths d(graph);
  std::mt19937 random(7);
  for (int trial = 0; trial < 20; ++trial) {
    const VertexId start = graph.vertices()[static_cast<std::size_t>(trial) % graph.vertices().size()];
    Path inner;
    for (VertexId v : graph.vertices()) {
      if (v != start) inner.push_back(v);
    }
    std::shuffle(inner.begin(), inner.end(), random);
    Path giant{start};
    giant.insert(giant.end(), inner.begin(), inner.end());
    giant.push_back(start);
    const std::size_t n = inner.size();
    for (int count = 1; count <= 3; ++count) {
      // Every way of cutting into at most `count` consecutive pieces (cuts a <= b, empty pieces allowed).
      long best = -1;
      for (std::size_t a = 0; a <= n; ++a) {
        for (std::size_t b = a; b <= n; ++b) {
          if (count < 3 && b != n) continue;
          if (count < 2 && a != n) continue;
          const long value =
              std::max({piece(inner, 0, a, start, d), piece(inner, a, b, start, d), piece(inner, b, n, start, d)});
          if (best < 0 || value < best) best = value;
        }
      }
      const std::vector<Path> tours = splitClosedTour(giant, count, d);
      ASSERT_EQ(tours.size(), static_cast<std::size_t>(count));
      EXPECT_EQ(longest(tours, d), best) << "trial " << trial << " count " << count;
      // The pieces, joined, give back the giant tour's order.
      Path joined;
      for (const Path& t : tours) {
        EXPECT_EQ(t.front(), start);
        EXPECT_EQ(t.back(), start);
        joined.insert(joined.end(), t.begin() + 1, t.end() - 1);
      }
      EXPECT_EQ(joined, inner);
    }
  }
}

// Distinct starts: against every way of cutting a random cycle into arcs that each hold one start, the arc's
// tour closed by one shortest walk; each robot's tour starts at its start and the arcs partition the cycle.
TEST(TourSplit, CycleAtStartsMatchesExhaustiveArcs) {
  const NavigationGraph graph(gridFromRows({".....", ".#.#.", ".....", "..#.."}));
  const AllPairsPaths d(graph);
  std::mt19937 random(11);
  for (int trial = 0; trial < 30; ++trial) {
    Path order = graph.vertices();
    std::shuffle(order.begin(), order.end(), random);
    const std::size_t n = order.size();
    const int robots = 2 + trial % 2;
    std::vector<std::size_t> at;  // the starts' positions on the cycle, increasing
    for (int i = 0; i < robots; ++i) at.push_back(static_cast<std::size_t>(i) * (n / robots) + trial % 3);
    std::vector<VertexId> starts;
    for (std::size_t p : at) starts.push_back(order[p]);
    std::shuffle(starts.begin(), starts.end(), random);  // any robot order
    Path cycle = order;
    cycle.push_back(order.front());
    // Arc cost of positions p .. q-1 (cyclic, q - p <= n): along the cycle, then one shortest walk back.
    auto arc = [&](std::size_t p, std::size_t q) {
      long length = 0;
      for (std::size_t k = p; k + 1 < q; ++k) length += d.distance(order[k % n], order[(k + 1) % n]);
      return q > p + 1 ? length + d.distance(order[(q - 1) % n], order[p % n]) : 0L;
    };
    // Every choice of the cuts: c_0 in (at[last], at[0] + n], c_j in (at[j-1], at[j]] lifted by n, so that
    // robot j's arc is c_j .. c_{j+1} - 1 and the last one ends at c_0 + n.
    long best = -1;
    std::vector<std::size_t> cut(static_cast<std::size_t>(robots));
    std::function<void(int)> rest = [&](int j) {
      if (j == robots) {
        long value = 0;
        for (int k = 0; k < robots; ++k) value = std::max(value, arc(cut[k], k + 1 < robots ? cut[k + 1] : cut[0] + n));
        if (best < 0 || value < best) best = value;
        return;
      }
      for (std::size_t c = at[j - 1] + 1; c <= at[j]; ++c) {
        cut[j] = c + n;
        rest(j + 1);
      }
    };
    for (std::size_t c0 = at[robots - 1] + 1; c0 <= at[0] + n; ++c0) {
      cut[0] = c0;
      rest(1);
    }
    const std::vector<Path> tours = splitCycleAtStarts(cycle, starts, d);
    ASSERT_EQ(tours.size(), starts.size());
    std::vector<VertexId> covered;
    for (std::size_t i = 0; i < tours.size(); ++i) {
      EXPECT_EQ(tours[i].front(), starts[i]);
      EXPECT_EQ(tours[i].back(), starts[i]);
      covered.insert(covered.end(), tours[i].begin(), tours[i].end() - 1);
    }
    std::sort(covered.begin(), covered.end());
    EXPECT_EQ(covered, graph.vertices()) << "trial " << trial;
    EXPECT_EQ(longest(tours, d), best) << "trial " << trial << " robots " << robots;
  }
  EXPECT_THROW(splitCycleAtStarts({0, 1, 0}, {0, 0}, d), std::invalid_argument);
  EXPECT_THROW(splitCycleAtStarts({0, 1, 0}, {6}, d), std::invalid_argument);
}

/// Sorted lengths, longest first.
std::vector<long> sortedLengths(const std::vector<Path>& tours, const ShortestPathSource& d) {
  std::vector<long> key;
  for (const Path& t : tours) key.push_back(tourLength(t, d));
  std::sort(key.begin(), key.end(), std::greater<long>());
  return key;
}

TEST(TourSplit, ResplitNeverLengthensAPlanAndKeepsItsVertices) {
  const NavigationGraph graph(gridFromRows({"......", ".#.##.", "......", "..#...", "......"}));
  const AllPairsPaths d(graph);
  std::mt19937 random(5);
  int shorter = 0;
  for (int trial = 0; trial < 60; ++trial) {
    // Random distinct starts and a random assignment of the other vertices, each tour in random order.
    Path order = graph.vertices();
    std::shuffle(order.begin(), order.end(), random);
    const int robots = 2 + trial % 4;
    const std::vector<VertexId> starts(order.begin(), order.begin() + robots);
    std::vector<Path> tours;
    for (VertexId s : starts) tours.push_back({s});
    for (std::size_t k = static_cast<std::size_t>(robots); k < order.size(); ++k) {
      tours[std::uniform_int_distribution<int>(0, robots - 1)(random)].push_back(order[k]);
    }
    for (int i = 0; i < robots; ++i) tours[i].push_back(starts[i]);
    bool changed = false;
    const std::vector<Path> result = resplitTours(tours, starts, d, &changed);
    ASSERT_EQ(result.size(), tours.size());
    std::vector<VertexId> covered;
    for (int i = 0; i < robots; ++i) {
      EXPECT_EQ(result[i].front(), starts[i]);
      EXPECT_EQ(result[i].back(), starts[i]);
      covered.insert(covered.end(), result[i].begin(), result[i].end());
    }
    std::sort(covered.begin(), covered.end());
    covered.erase(std::unique(covered.begin(), covered.end()), covered.end());
    EXPECT_EQ(covered, graph.vertices()) << "trial " << trial;
    const std::vector<long> before = sortedLengths(tours, d);
    const std::vector<long> after = sortedLengths(result, d);
    EXPECT_LE(after, before) << "trial " << trial;
    EXPECT_EQ(changed, after < before) << "trial " << trial;
    if (!changed) {
      EXPECT_EQ(result, tours);
    }
    shorter += after[0] < before[0] ? 1 : 0;
  }
  // Random assignments are far from balanced: the optimal cut of their chain shortens most of them.
  EXPECT_GE(shorter, 40);
}

TEST(TourSplit, ResplitMovesWorkAlongAChainOfTours) {
  // A corridor of 12 cells with robots at 0, 4 and 8: robot 0 holds 1, 2, 3, 5, 6 (12 moves), robot 4 nothing,
  // robot 8 holds 7, 9, 10, 11 (8 moves). The chain is 0 1 2 3 5 6 | 4 | 8 7 9 10 11; its optimal cut gives robot 4
  // the cells 5 and 6 (4 moves) and robot 0 the cells 1..3 (6 moves), robot 8 keeps its 8: work moved from robot 0
  // to robot 4, which no move between the longest tour and one other reaches in one step.
  const NavigationGraph graph(gridFromRows({"............"}));
  const AllPairsPaths d(graph);
  const std::vector<VertexId> starts = {0, 4, 8};
  const std::vector<Path> tours = {{0, 1, 2, 3, 5, 6, 0}, {4, 4}, {8, 7, 9, 10, 11, 8}};
  ASSERT_EQ(sortedLengths(tours, d), (std::vector<long>{12, 8, 0}));
  bool changed = false;
  const std::vector<Path> result = resplitTours(tours, starts, d, &changed);
  EXPECT_TRUE(changed);
  EXPECT_EQ(sortedLengths(result, d), (std::vector<long>{8, 6, 4}));
  EXPECT_THROW(resplitTours(tours, {0, 4}, d), std::invalid_argument);
  EXPECT_THROW(resplitTours(tours, {0, 4, 4}, d), std::invalid_argument);
  EXPECT_THROW(resplitTours({{1, 0}, {4, 4}, {8, 8}}, starts, d), std::invalid_argument);
}

TEST(TourSplit, RejectsBrokenInput) {
  const NavigationGraph graph(gridFromRows({"..#.."}));
  const AllPairsPaths d(graph);
  EXPECT_THROW(splitClosedTour({0, 1, 0}, 0, d), std::invalid_argument);
  EXPECT_THROW(splitClosedTour({0, 1}, 2, d), std::invalid_argument);
  EXPECT_THROW(splitClosedTour({}, 2, d), std::invalid_argument);
  EXPECT_THROW(splitClosedTour({0, 3, 0}, 2, d), std::invalid_argument);  // 3 is across the wall
}

}  // namespace
}  // namespace swarm_coverage
