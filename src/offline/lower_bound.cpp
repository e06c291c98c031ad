#include "swarm_coverage/offline/lower_bound.h"

#include <algorithm>
#include <deque>
#include <set>
#include <stdexcept>

#include "swarm_coverage/offline/offline_plan.h"

namespace swarm_coverage {
namespace {

/// The even value ceil(count / robots) + 1 (0 when count <= 0): parts (a) and (e).
int evenCountingBound(long count, long robots) {
  if (count <= 0) return 0;
  long bound = (count + robots - 1) / robots + 1;
  if (bound % 2 != 0) ++bound;
  return static_cast<int>(bound);
}

/// The bound from the nearest-start distance of every vertex (-1: unreachable).
CoverageLowerBound boundFrom(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                             const std::vector<int>& nearest) {
  const std::set<VertexId> distinct(starts.begin(), starts.end());
  const long robots = static_cast<long>(starts.size());
  long reachable = 0;
  long colour_count[2] = {0, 0};
  int farthest = 0;
  for (VertexId v : graph.vertices()) {
    if (nearest[v] < 0) continue;
    ++reachable;
    if (!distinct.count(v)) ++colour_count[(graph.map().rowOf(v) + graph.map().colOf(v)) % 2];
    farthest = std::max(farthest, nearest[v]);
  }
  CoverageLowerBound bound;
  const long others = reachable - static_cast<long>(distinct.size());
  bound.counting = evenCountingBound(others, robots);
  bound.pendant_bridges = others > 0 ? countPendantBridges(graph, starts) : 0;
  bound.dead_end = evenCountingBound(others + bound.pendant_bridges, robots);
  const long larger_colour = std::max(colour_count[0], colour_count[1]);
  bound.colour = static_cast<int>(2 * ((larger_colour + robots - 1) / robots));
  bound.distance = 2 * farthest;
  bound.value = std::max({bound.counting, bound.dead_end, bound.colour, bound.distance});
  bound.kind =
      "closed-walk: max(even ceil((|V|-k)/N) + 1, even ceil((|V|-k+|pendant bridges|)/N) + 1, "
      "2 ceil(max(|B-S|,|W-S|)/N), 2 max_v min_i d(s_i, v))";
  return bound;
}

}  // namespace

int countPendantBridges(const NavigationGraph& graph, const std::vector<VertexId>& starts) {
  checkStarts(graph, starts, "countPendantBridges");
  const int cells = graph.cellCount();
  std::vector<char> is_start(cells, 0);
  for (VertexId s : starts) is_start[s] = 1;
  std::vector<int> entered(cells, -1);  // depth-first entry time, -1: not seen
  std::vector<int> low(cells, 0);
  std::vector<int> starts_below(cells, 0);  // distinct starts in the depth-first subtree
  int count = 0;
  int clock = 0;
  struct Frame {
    VertexId v;
    VertexId parent;
    int next;  // index of the next neighbour to look at
  };
  for (VertexId root : starts) {
    if (entered[root] >= 0) continue;
    // One component: iterative Tarjan bridge search; a tree edge (p, c) is a bridge when low[c] > entered[p].
    std::vector<std::pair<VertexId, VertexId>> tree_edges;  // (parent, child), in finishing order
    std::vector<Frame> stack{{root, -1, 0}};
    entered[root] = low[root] = clock++;
    starts_below[root] = is_start[root];
    while (!stack.empty()) {
      Frame& top = stack.back();
      const VertexRange next = graph.neighbours(top.v);
      if (top.next < next.size()) {
        const VertexId w = next[top.next++];
        if (w == top.parent) continue;  // a 4-connected grid has no parallel edges
        if (entered[w] >= 0) {
          low[top.v] = std::min(low[top.v], entered[w]);
          continue;
        }
        entered[w] = low[w] = clock++;
        starts_below[w] = is_start[w];
        stack.push_back({w, top.v, 0});
        continue;
      }
      const Frame done = top;
      stack.pop_back();
      if (done.parent >= 0) {
        low[done.parent] = std::min(low[done.parent], low[done.v]);
        starts_below[done.parent] += starts_below[done.v];
        tree_edges.emplace_back(done.parent, done.v);
      }
    }
    // The root is a start, so a bridge's start-free side, if any, is always the child's subtree.
    for (const auto& edge : tree_edges) {
      const VertexId p = edge.first;
      const VertexId c = edge.second;
      if (low[c] > entered[p] && starts_below[c] == 0 && !is_start[p]) ++count;
    }
  }
  return count;
}

CoverageLowerBound closedWalkLowerBound(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                                        const ShortestPathSource& paths) {
  checkStarts(graph, starts, "closedWalkLowerBound");
  const std::set<VertexId> distinct(starts.begin(), starts.end());
  std::vector<int> nearest(graph.cellCount(), -1);
  for (VertexId v : graph.vertices()) {
    for (VertexId s : distinct) {
      const int d = paths.distance(s, v);
      if (d >= 0 && (nearest[v] < 0 || d < nearest[v])) nearest[v] = d;
    }
  }
  return boundFrom(graph, starts, nearest);
}

CoverageLowerBound closedWalkLowerBound(const NavigationGraph& graph, const std::vector<VertexId>& starts) {
  checkStarts(graph, starts, "closedWalkLowerBound");
  std::vector<int> nearest(graph.cellCount(), -1);
  std::deque<VertexId> queue;
  for (VertexId s : starts) {
    if (nearest[s] < 0) {
      nearest[s] = 0;
      queue.push_back(s);
    }
  }
  while (!queue.empty()) {
    const VertexId v = queue.front();
    queue.pop_front();
    for (VertexId w : graph.neighbours(v)) {
      if (nearest[w] >= 0) continue;
      nearest[w] = nearest[v] + 1;
      queue.push_back(w);
    }
  }
  return boundFrom(graph, starts, nearest);
}

}  // namespace swarm_coverage
