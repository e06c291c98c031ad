/// @file scripted_run.h
/// Drives one online coverage algorithm along a scripted walk on the obstacle-free 4x4 map of thesis
/// appendix A, for the tests of the four algorithms (node_counting_test.cpp ... patrol_graph_star_test.cpp).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/online/online_algorithm.h"

namespace swarm_coverage {
namespace testing_support {

/// Chooses, at each tie, the vertex the test scripted next; records whether the script was allowed.
class ScriptedTieBreaker : public TieBreaker {
 public:
  VertexId wanted = -1;
  bool wanted_was_candidate = true;
  int pick(const VertexId* candidates, int n) override {
    for (int i = 0; i < n; ++i)
      if (candidates[i] == wanted) return i;
    wanted_was_candidate = false;
    return 0;
  }
};

using CountGrid = std::vector<int>;  // 16 entries, row-major

inline NavigationGraph free4x4() { return NavigationGraph(GridMap(4, 4)); }

/// Drives one robot along `script` (script[0] = start) and returns the visit map at each t in `times`,
/// failing if the algorithm could not have chosen a scripted vertex.
struct ScriptedRun {
  std::vector<CountGrid> visits;
  std::vector<CountGrid> lrta;
};

inline ScriptedRun runScript(const OnlineCoverageAlgorithm& algorithm, const std::vector<VertexId>& script,
                             const std::vector<int>& times) {
  CountMap counts = algorithm.makeCountMap();
  counts.countStarts({script[0]});
  ScriptedTieBreaker ties;
  ScriptedRun run;
  auto snapshot = [&](int t) {
    if (std::find(times.begin(), times.end(), t) == times.end()) return;
    run.visits.push_back(counts.visitCounts());
    if (counts.fields().lrta) run.lrta.push_back(counts.lrtaValues());
  };
  snapshot(0);
  for (std::size_t t = 1; t < script.size(); ++t) {
    ties.wanted = script[t];
    CountUpdate u;
    EXPECT_TRUE(algorithm.decide(counts, script[t - 1], 0, static_cast<std::uint32_t>(t), ties, &u));
    EXPECT_TRUE(ties.wanted_was_candidate)
        << algorithm.name() << ": step " << t << " to " << script[t] << " is not a best choice";
    EXPECT_EQ(u.to, script[t]) << algorithm.name() << ": step " << t;
    EXPECT_EQ(u.from, script[t - 1]);
    EXPECT_EQ(u.seq, t);
    counts.apply(u);
    snapshot(static_cast<int>(t));
  }
  return run;
}

/// Plays `walk` (walk[0] = start, each next vertex forced through the tie breaker), then lets `algorithm`
/// choose at walk.back() preferring `next`: whether `next` was among its best choices; its choice in *chosen.
inline bool wouldChoose(const OnlineCoverageAlgorithm& algorithm, const std::vector<VertexId>& walk, VertexId next,
                        VertexId* chosen) {
  CountMap counts = algorithm.makeCountMap();
  counts.countStarts({walk[0]});
  ScriptedTieBreaker ties;
  CountUpdate u;
  for (std::size_t t = 1; t < walk.size(); ++t) {
    ties.wanted = walk[t];
    EXPECT_TRUE(algorithm.decide(counts, walk[t - 1], 0, static_cast<std::uint32_t>(t), ties, &u));
    counts.apply(u);
  }
  ties.wanted = next;
  ties.wanted_was_candidate = true;
  EXPECT_TRUE(algorithm.decide(counts, walk.back(), 0, static_cast<std::uint32_t>(walk.size()), ties, &u));
  *chosen = u.to;
  return ties.wanted_was_candidate;
}

}  // namespace testing_support
}  // namespace swarm_coverage
