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

/// The optimum L* = min max_i l(P_i) over closed walks from the starts covering every vertex, by
/// breadth-first search over (vertex, visited set) states per robot and a subset DP over the robots.
inline int exactMinMaxCoverage(const NavigationGraph& graph, const std::vector<VertexId>& starts) {
  const int n = graph.vertexCount();
  if (n > 12) throw std::invalid_argument("exactMinMaxCoverage: graph too large");
  const int subsets = 1 << n;
  const int full = subsets - 1;
  const int kInf = std::numeric_limits<int>::max() / 2;
  std::vector<std::vector<int>> cover;  // cover[i][S]: shortest closed walk of robot i visiting >= S
  for (VertexId s : starts) {
    const int s_index = graph.denseIndex(s);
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
    cover.push_back(f);
  }
  std::vector<int> best = cover[0];
  for (std::size_t i = 1; i < cover.size(); ++i) {
    std::vector<int> next(subsets, kInf);
    for (int mask = 0; mask < subsets; ++mask) {
      for (int part = mask;; part = (part - 1) & mask) {
        next[mask] = std::min(next[mask], std::max(best[mask ^ part], cover[i][part]));
        if (part == 0) break;
      }
    }
    best = next;
  }
  return best[full];
}

}  // namespace testing_support
}  // namespace swarm_coverage
