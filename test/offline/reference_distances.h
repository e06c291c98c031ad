// Test-only all-pairs breadth-first distances implementing ShortestPathSource (small maps only).
// TODO(helper-e): replace by the core's shortest paths once merged.
#pragma once

#include <deque>
#include <stdexcept>
#include <vector>

#include "swarm_coverage/offline/shortest_path_source.h"

namespace swarm_coverage {
namespace testing_support {

class ReferenceDistances : public ShortestPathSource {
 public:
  explicit ReferenceDistances(const NavigationGraph& graph) : graph_(graph), n_(graph.cellCount()) {
    dist_.assign(static_cast<std::size_t>(n_) * n_, -1);
    parent_.assign(static_cast<std::size_t>(n_) * n_, -1);
    for (VertexId s : graph.vertices()) {
      int* d = &dist_[static_cast<std::size_t>(s) * n_];
      VertexId* par = &parent_[static_cast<std::size_t>(s) * n_];
      std::deque<VertexId> queue{s};
      d[s] = 0;
      while (!queue.empty()) {
        const VertexId u = queue.front();
        queue.pop_front();
        for (VertexId w : graph.neighbours(u)) {
          if (d[w] >= 0) continue;
          d[w] = d[u] + 1;
          par[w] = u;
          queue.push_back(w);
        }
      }
    }
  }
  int distance(VertexId from, VertexId to) const override {
    if (!graph_.isVertex(from) || !graph_.isVertex(to)) throw std::out_of_range("ReferenceDistances: not a vertex");
    return dist_[static_cast<std::size_t>(from) * n_ + to];
  }
  Path shortestPath(VertexId from, VertexId to) const override {
    if (distance(from, to) < 0) throw std::invalid_argument("ReferenceDistances: unreachable");
    Path reversed;
    for (VertexId v = to; v != from; v = parent_[static_cast<std::size_t>(from) * n_ + v]) reversed.push_back(v);
    reversed.push_back(from);
    return Path(reversed.rbegin(), reversed.rend());
  }

 private:
  const NavigationGraph& graph_;
  int n_;
  std::vector<int> dist_;
  std::vector<VertexId> parent_;
};

}  // namespace testing_support
}  // namespace swarm_coverage
