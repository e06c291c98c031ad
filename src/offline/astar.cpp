#include "swarm_coverage/offline/astar.h"

#include <algorithm>
#include <cstdlib>
#include <queue>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace swarm_coverage {

Path findPathAStar(const NavigationGraph& graph, VertexId from, VertexId to) {
  if (!graph.isVertex(from) || !graph.isVertex(to)) throw std::out_of_range("findPathAStar: endpoint is not a vertex");
  if (from == to) return {from};
  const GridMap& map = graph.map();
  const int to_row = map.rowOf(to);
  const int to_col = map.colOf(to);
  auto heuristic = [&](VertexId v) { return std::abs(map.rowOf(v) - to_row) + std::abs(map.colOf(v) - to_col); };

  std::vector<int> g(graph.cellCount(), -1);
  std::vector<VertexId> parent(graph.cellCount(), -1);
  std::vector<char> closed(graph.cellCount(), 0);
  // (f, -g, id): smallest f, then the larger g, then the smaller id.
  using Entry = std::tuple<int, int, VertexId>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  g[from] = 0;
  open.emplace(heuristic(from), 0, from);
  while (!open.empty()) {
    const VertexId u = std::get<2>(open.top());
    open.pop();
    if (closed[u]) continue;
    closed[u] = 1;
    if (u == to) break;
    for (VertexId w : graph.neighbours(u)) {
      if (closed[w]) continue;
      const int gw = g[u] + 1;
      if (g[w] < 0 || gw < g[w]) {
        g[w] = gw;
        parent[w] = u;
        open.emplace(gw + heuristic(w), -gw, w);
      }
    }
  }
  if (!closed[to]) return {};
  Path path;
  for (VertexId v = to; v != -1; v = parent[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace swarm_coverage
