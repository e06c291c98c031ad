#include "swarm_coverage/online/online_lower_bound.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "swarm_coverage/core/bfs_distances.h"

namespace swarm_coverage {

const char* const kOnlineLowerBoundKind = "open-walk: max(ceil((c|V| - N)/N), max_v min_i d(s_i, v))";

int onlineLowerBound(const NavigationGraph& graph, const std::vector<VertexId>& starts, int min_visits) {
  if (starts.empty()) throw std::invalid_argument("onlineLowerBound: no starts");
  if (min_visits < 1) throw std::invalid_argument("onlineLowerBound: min_visits must be >= 1");
  std::vector<VertexId> distinct(starts);
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::vector<int> nearest(graph.cellCount(), kUnreachable);
  for (VertexId s : distinct) {
    if (!graph.isVertex(s))
      throw std::invalid_argument("onlineLowerBound: start " + std::to_string(s) + " is not a vertex");
    const std::vector<int> d = bfsDistances(graph, s);
    for (VertexId v : graph.vertices())
      if (d[v] != kUnreachable && (nearest[v] == kUnreachable || d[v] < nearest[v])) nearest[v] = d[v];
  }
  int farthest = 0;
  for (VertexId v : graph.vertices()) farthest = std::max(farthest, nearest[v]);
  const long long n = static_cast<long long>(starts.size());
  const long long needed = static_cast<long long>(min_visits) * graph.vertexCount() - n;
  const long long by_visits = needed <= 0 ? 0 : (needed + n - 1) / n;
  return static_cast<int>(std::max<long long>(by_visits, farthest));
}

}  // namespace swarm_coverage
