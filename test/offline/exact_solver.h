// Test-only exact solver of the min-max closed-walk coverage problem for tiny graphs (<= ~10 vertices).
#pragma once

#include <algorithm>
#include <deque>
#include <limits>
#include <stdexcept>
#include <vector>

#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {
namespace testing_support {

/// cost[S] for one robot starting at `start`: the length of the shortest closed walk from it that visits at
/// least the vertex set S (bit i: graph.vertices()[i]), or a huge value when none does. Breadth-first search over
/// (vertex, visited set) states, then a superset minimum.
inline std::vector<int> exactClosedWalkCosts(const NavigationGraph& graph, VertexId start) {
  const int n = graph.vertexCount();
  if (n > 12) throw std::invalid_argument("exactClosedWalkCosts: graph too large");
  const int subsets = 1 << n;
  const int full = subsets - 1;
  const int kInf = std::numeric_limits<int>::max() / 2;
  const int s_index = graph.denseIndex(start);
  std::vector<int> dist(static_cast<std::size_t>(n) * subsets, -1);
  std::deque<int> queue;
  const int first = s_index * subsets + (1 << s_index);
  dist[first] = 0;
  queue.push_back(first);
  while (!queue.empty()) {
    const int state = queue.front();
    queue.pop_front();
    const int u = state / subsets;
    const int mask = state % subsets;
    for (VertexId w : graph.neighbours(graph.vertices()[u])) {
      const int wi = graph.denseIndex(w);
      const int next = wi * subsets + (mask | (1 << wi));
      if (dist[next] >= 0) continue;
      dist[next] = dist[state] + 1;
      queue.push_back(next);
    }
  }
  std::vector<int> f(subsets, kInf);
  for (int mask = 0; mask < subsets; ++mask) {
    const int d = dist[s_index * subsets + mask];
    if (d >= 0) f[mask] = d;
  }
  for (int bit = 0; bit < n; ++bit) {  // superset minimum
    for (int mask = full; mask >= 0; --mask) {
      if (!(mask & (1 << bit))) f[mask] = std::min(f[mask], f[mask | (1 << bit)]);
    }
  }
  return f;
}

/// best[S] = min over splits of S among two groups of robots of the larger cost: the subset DP step that adds a
/// robot (or a group) with costs `more` to a group with costs `best`.
inline std::vector<int> exactCombineCosts(const std::vector<int>& best, const std::vector<int>& more) {
  const int subsets = static_cast<int>(best.size());
  std::vector<int> next(subsets, std::numeric_limits<int>::max() / 2);
  for (int mask = 0; mask < subsets; ++mask) {
    for (int part = mask;; part = (part - 1) & mask) {
      next[mask] = std::min(next[mask], std::max(best[mask ^ part], more[part]));
      if (part == 0) break;
    }
  }
  return next;
}

/// The optimum of a group with costs `best` and one more robot with costs `last`, for the full vertex set only.
inline int exactMinMaxOfFull(const std::vector<int>& best, const std::vector<int>& last) {
  const int full = static_cast<int>(best.size()) - 1;
  int optimum = std::numeric_limits<int>::max() / 2;
  for (int part = full;; part = (part - 1) & full) {
    optimum = std::min(optimum, std::max(best[full ^ part], last[part]));
    if (part == 0) break;
  }
  return optimum;
}

/// The optimum L* = min max_i l(P_i) over closed walks from the starts covering every vertex, by
/// breadth-first search over (vertex, visited set) states per robot and a subset DP over the robots.
inline int exactMinMaxCoverage(const NavigationGraph& graph, const std::vector<VertexId>& starts) {
  if (graph.vertexCount() > 12) throw std::invalid_argument("exactMinMaxCoverage: graph too large");
  std::vector<int> best = exactClosedWalkCosts(graph, starts[0]);
  for (std::size_t i = 1; i < starts.size(); ++i) {
    const std::vector<int> more = exactClosedWalkCosts(graph, starts[i]);
    if (i + 1 == starts.size()) return exactMinMaxOfFull(best, more);
    best = exactCombineCosts(best, more);
  }
  return best.back();
}

}  // namespace testing_support
}  // namespace swarm_coverage
