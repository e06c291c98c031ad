#include "swarm_coverage/offline/lower_bound.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace swarm_coverage {

CoverageLowerBound closedWalkLowerBound(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                                        const ShortestPathSource& paths) {
  if (starts.empty()) throw std::invalid_argument("closedWalkLowerBound: no robots");
  for (VertexId s : starts) {
    if (!graph.isVertex(s)) throw std::invalid_argument("closedWalkLowerBound: a start is not a free cell");
  }
  const std::set<VertexId> distinct(starts.begin(), starts.end());
  const long robots = static_cast<long>(starts.size());
  long reachable = 0;
  long colour_count[2] = {0, 0};
  int farthest = 0;
  for (VertexId v : graph.vertices()) {
    int nearest = -1;
    for (VertexId s : distinct) {
      const int d = paths.distance(s, v);
      if (d >= 0 && (nearest < 0 || d < nearest)) nearest = d;
    }
    if (nearest < 0) continue;
    ++reachable;
    if (!distinct.count(v)) ++colour_count[(graph.map().rowOf(v) + graph.map().colOf(v)) % 2];
    farthest = std::max(farthest, nearest);
  }
  CoverageLowerBound bound;
  const long others = reachable - static_cast<long>(distinct.size());
  if (others > 0) {
    long counting = (others + robots - 1) / robots + 1;
    if (counting % 2 != 0) ++counting;
    bound.counting = static_cast<int>(counting);
  }
  const long larger_colour = std::max(colour_count[0], colour_count[1]);
  bound.colour = static_cast<int>(2 * ((larger_colour + robots - 1) / robots));
  bound.distance = 2 * farthest;
  bound.value = std::max({bound.counting, bound.colour, bound.distance});
  bound.kind = "closed-walk: max(even ceil((|V|-k)/N) + 1, 2 ceil(max(|B-S|,|W-S|)/N), 2 max_v min_i d(s_i, v))";
  return bound;
}

}  // namespace swarm_coverage
