#include "swarm_coverage/offline/vrp_greedy.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include "swarm_coverage/offline/astar.h"

namespace swarm_coverage {
namespace {

constexpr long kInfinity = std::numeric_limits<long>::max() / 4;

/// U of Algorithm 6 line 1: every vertex except the starts, as a per-cell flag.
std::vector<char> initialUnvisited(const NavigationGraph& graph, const std::vector<VertexId>& starts, int* count) {
  std::vector<char> in_u(graph.cellCount(), 0);
  for (VertexId v : graph.vertices()) in_u[v] = 1;
  for (VertexId s : starts) in_u[s] = 0;
  *count = 0;
  for (VertexId v : graph.vertices()) *count += in_u[v];
  return in_u;
}

constexpr std::size_t kDenseAStarEntries = std::size_t{1} << 22;  // 16 MB of lengths: grids up to 2048 cells
constexpr int kUnknownLength = -1;

/// Memoised A* walk lengths (the contextual planners test the same pairs many times); walks themselves are
/// searched again only for the chosen insertion.
class AStarCache {
 public:
  explicit AStarCache(const NavigationGraph& graph) : graph_(graph), cells_(graph.cellCount()) {
    if (cells_ * cells_ <= kDenseAStarEntries) dense_.assign(cells_ * cells_, kUnknownLength);
  }
  /// Moves of the A* walk from -> to; 0 when unreachable (from != to always holds here).
  int length(VertexId from, VertexId to) {
    const std::size_t key = static_cast<std::size_t>(from) * cells_ + to;
    if (!dense_.empty()) {
      if (dense_[key] == kUnknownLength) dense_[key] = pathLength(findPathAStar(graph_, from, to));
      return dense_[key];
    }
    auto it = sparse_.find(key);
    if (it == sparse_.end()) it = sparse_.emplace(key, pathLength(findPathAStar(graph_, from, to))).first;
    return it->second;
  }
  Path walk(VertexId from, VertexId to) const { return findPathAStar(graph_, from, to); }

 private:
  const NavigationGraph& graph_;
  std::size_t cells_;
  std::vector<int> dense_;
  std::unordered_map<std::size_t, int> sparse_;
};

/// Algorithm 6 with contextual insertion (NN of §4.3 when `neighbours_only`, A* of §4.4 otherwise).
OfflinePlan planContextual(const NavigationGraph& graph, const std::vector<VertexId>& starts, bool neighbours_only) {
  const int robots = static_cast<int>(starts.size());
  int remaining = 0;
  std::vector<char> in_u = initialUnvisited(graph, starts, &remaining);
  AStarCache astar(graph);
  std::vector<Path> walks;
  std::vector<long> lengths(robots, 0);
  for (VertexId s : starts) walks.push_back({s, s});

  OfflinePlan plan;
  plan.starts = starts;
  while (remaining > 0) {
    const long longest = *std::max_element(lengths.begin(), lengths.end());
    long best_delta = kInfinity;
    int best_robot = -1;
    int best_position = -1;
    VertexId best_vertex = -1;
    for (VertexId v : graph.vertices()) {
      if (!in_u[v]) continue;
      for (int i = 0; i < robots; ++i) {
        const Path& walk = walks[i];
        long min_length = kInfinity;
        for (std::size_t p = 1; p < walk.size(); ++p) {
          const VertexId a = walk[p - 1];
          const VertexId b = walk[p];
          const bool there_is_edge = graph.adjacent(a, v);
          if (neighbours_only && !there_is_edge) continue;
          const int there = there_is_edge ? 1 : astar.length(a, v);
          const int back = graph.adjacent(v, b) ? 1 : astar.length(v, b);
          if (there <= 0 || back <= 0) continue;  // unreachable (v != a, b since v is in U)
          const long tentative = lengths[i] - (a == b ? 0 : 1) + there + back;
          if (tentative < min_length) {
            min_length = tentative;
            const long delta = min_length - longest;  // eq. 4.4
            if (delta < best_delta) {
              best_delta = delta;
              best_vertex = v;
              best_robot = i;
              best_position = static_cast<int>(p);
            }
          }
        }
      }
    }
    if (best_robot < 0) break;
    Path& walk = walks[best_robot];
    const VertexId a = walk[best_position - 1];
    const VertexId b = walk[best_position];
    Path piece = astar.walk(a, best_vertex);  // a .. v
    const Path back = astar.walk(best_vertex, b);
    piece.insert(piece.end(), back.begin() + 1, back.end());  // a .. v .. b
    for (VertexId u : piece) {
      if (in_u[u]) {
        in_u[u] = 0;
        --remaining;
      }
    }
    lengths[best_robot] += pathLength(piece) - (a == b ? 0 : 1);
    walk.insert(walk.begin() + best_position, piece.begin() + 1, piece.end() - 1);
  }
  plan.status = remaining == 0 ? PlanStatus::kComplete : PlanStatus::kStuck;
  plan.unvisited = remaining;
  for (Path& walk : walks) {
    if (walk.size() == 2 && walk[0] == walk[1]) walk.pop_back();  // (s, s): the robot stays
  }
  plan.tours = walks;
  plan.walks = walks;
  return plan;
}

void finishPostInsertion(OfflinePlan* plan, std::vector<Path> tours, int remaining, const ShortestPathSource& paths) {
  plan->status = remaining == 0 ? PlanStatus::kComplete : PlanStatus::kStuck;
  plan->unvisited = remaining;
  plan->walks.clear();
  for (const Path& tour : tours) plan->walks.push_back(expandTour(tour, paths));
  plan->tours = std::move(tours);
}

/// The insertion of w into a tour at position p, splitting the edge (a, b) into (a, w) and (w, b).
struct TourSplit {
  int p;
  VertexId a, w, b;
  long d_aw, d_wb;
};

/// Keeps (cost, position), the cheapest insertion of v into `tour` (smallest position among equal costs), up to
/// date after `split` was applied to the tour: O(1) unless the split edge was v's best and neither new edge is
/// as cheap, then a rescan of the tour.
template <class Distance>
void refreshCheapestInsertion(VertexId v, const TourSplit& split, const Path& tour, const Distance& dist, long* cost,
                              int* position) {
  const int p = split.p;
  const long d_vw = dist(v, split.w);
  const long c1 = dist(split.a, v) + d_vw - split.d_aw;  // at position p
  const long c2 = d_vw + dist(v, split.b) - split.d_wb;  // at position p + 1
  if (*position == p) {
    // The best edge (a, b) was split. (cost, p) was the first minimum, so every position before p costs more
    // than `cost` and every later one at least `cost`: if a new edge costs <= `cost` it is the new best (the
    // earlier of the two on a tie); otherwise rescan the tour.
    if (c1 <= *cost || c2 <= *cost) {
      *cost = c1 <= c2 ? c1 : c2;
      *position = c1 <= c2 ? p : p + 1;
      return;
    }
    *cost = kInfinity;
    for (std::size_t q = 1; q < tour.size(); ++q) {
      const long c = static_cast<long>(dist(tour[q - 1], v)) + dist(v, tour[q]) - dist(tour[q - 1], tour[q]);
      if (c < *cost) {
        *cost = c;
        *position = static_cast<int>(q);
      }
    }
    return;
  }
  if (*position > p) ++*position;
  // Lexicographic (cost, position): p < p + 1, and the old position is either < p or > p + 1.
  if (*position < p) {
    if (c1 < *cost) {
      *cost = c1;
      *position = p;
    }
    if (c2 < *cost) {
      *cost = c2;
      *position = p + 1;
    }
    return;
  }
  const long old_cost = *cost;
  const int old_position = *position;
  *cost = c1;
  *position = p;
  if (c2 < *cost) {
    *cost = c2;
    *position = p + 1;
  }
  if (old_cost < *cost) {
    *cost = old_cost;
    *position = old_position;
  }
}

/// The incremental greedy over any distance callable `dist(u, v)` (a template so that the matrix lookup of
/// AllPairsPaths inlines); `paths` gives the walks of the post-insertion.
template <class Distance>
OfflinePlan fastGreedy(const NavigationGraph& graph, const std::vector<VertexId>& starts, const Distance& dist,
                       const ShortestPathSource& paths) {
  const int robots = static_cast<int>(starts.size());
  int remaining = 0;
  const std::vector<char> in_u_cells = initialUnvisited(graph, starts, &remaining);
  // Candidates: the vertices of U in increasing id order, compacted as they leave U.
  std::vector<VertexId> candidates;
  for (VertexId v : graph.vertices()) {
    if (in_u_cells[v]) candidates.push_back(v);
  }
  const int n = static_cast<int>(candidates.size());
  // best_cost[i * n + k], best_position[i * n + k]: cheapest insertion of candidates[k] into tour i, smallest
  // position among equal costs; kInfinity when unreachable.
  std::vector<long> best_cost(static_cast<std::size_t>(robots) * n, kInfinity);
  std::vector<int> best_position(static_cast<std::size_t>(robots) * n, 1);
  std::vector<Path> tours;
  std::vector<long> lengths(robots, 0);
  for (int i = 0; i < robots; ++i) {
    tours.push_back({starts[i], starts[i]});
    for (int k = 0; k < n; ++k) {
      const int d = dist(starts[i], candidates[k]);
      if (d >= 0) best_cost[static_cast<std::size_t>(i) * n + k] = 2L * d;
    }
  }
  std::vector<int> alive(n);  // indices into candidates still in U, increasing
  for (int k = 0; k < n; ++k) alive[k] = k;

  while (!alive.empty()) {
    long best_value = kInfinity;
    int best_slot = -1;
    int best_robot = -1;
    for (std::size_t slot = 0; slot < alive.size(); ++slot) {
      const int k = alive[slot];
      for (int i = 0; i < robots; ++i) {
        const long c = best_cost[static_cast<std::size_t>(i) * n + k];
        if (c >= kInfinity) continue;
        if (lengths[i] + c < best_value) {
          best_value = lengths[i] + c;
          best_slot = static_cast<int>(slot);
          best_robot = i;
        }
      }
    }
    if (best_robot < 0) break;
    const int chosen = alive[best_slot];
    const VertexId w = candidates[chosen];
    const std::size_t row = static_cast<std::size_t>(best_robot) * n;
    const int p = best_position[row + chosen];
    Path& tour = tours[best_robot];
    const VertexId a = tour[p - 1];
    const VertexId b = tour[p];
    lengths[best_robot] = best_value;
    tour.insert(tour.begin() + p, w);
    alive.erase(alive.begin() + best_slot);

    // Update tour best_robot's entries: edge (a, b) at position p became (a, w) at p and (w, b) at p + 1.
    const TourSplit split{p, a, w, b, dist(a, w), dist(w, b)};
    for (int k : alive) {
      long& cost = best_cost[row + k];
      if (cost >= kInfinity) continue;  // unreachable from this robot's component
      refreshCheapestInsertion(candidates[k], split, tour, dist, &cost, &best_position[row + k]);
    }
  }
  OfflinePlan plan;
  plan.starts = starts;
  finishPostInsertion(&plan, std::move(tours), static_cast<int>(alive.size()), paths);
  return plan;
}

/// Dense index per cell id (-1 for blocked cells), for unchecked matrix lookups.
std::vector<int> denseIndexTable(const NavigationGraph& graph) {
  std::vector<int> dense(graph.cellCount(), -1);
  for (VertexId v : graph.vertices()) dense[v] = graph.denseIndex(v);
  return dense;
}

}  // namespace

OfflinePlan planGreedyNearestNeighbour(const NavigationGraph& graph, const std::vector<VertexId>& starts) {
  checkStarts(graph, starts, "planGreedyNearestNeighbour");
  return planContextual(graph, starts, true);
}

OfflinePlan planGreedyAStar(const NavigationGraph& graph, const std::vector<VertexId>& starts) {
  checkStarts(graph, starts, "planGreedyAStar");
  return planContextual(graph, starts, false);
}

OfflinePlan planGreedyFloydWarshall(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                                    const ShortestPathSource& paths) {
  checkStarts(graph, starts, "planGreedyFloydWarshall");
  const int robots = static_cast<int>(starts.size());
  int remaining = 0;
  std::vector<char> in_u = initialUnvisited(graph, starts, &remaining);
  std::vector<Path> tours;
  std::vector<long> lengths(robots, 0);
  for (VertexId s : starts) tours.push_back({s, s});

  while (remaining > 0) {
    const long longest = *std::max_element(lengths.begin(), lengths.end());  // line 7
    long best_delta = kInfinity;                                             // line 6
    int best_robot = -1;                                                     // line 8
    int best_position = -1;
    VertexId best_vertex = -1;
    for (VertexId v : graph.vertices()) {  // line 9
      if (!in_u[v]) continue;
      for (int i = 0; i < robots; ++i) {  // line 10
        const Path& tour = tours[i];
        long min_length = kInfinity;                     // line 11
        for (std::size_t p = 1; p < tour.size(); ++p) {  // line 12: between the start and the end
          const int there = paths.distance(tour[p - 1], v);
          const int back = paths.distance(v, tour[p]);
          if (there < 0 || back < 0) continue;
          const long tentative = lengths[i] - paths.distance(tour[p - 1], tour[p]) + there + back;  // line 13
          if (tentative < min_length) {                                                             // line 14
            min_length = tentative;                                                                 // line 15
            const long delta = min_length - longest;                                                // line 16
            if (delta < best_delta) {                                                               // line 17
              best_delta = delta;
              best_vertex = v;
              best_robot = i;
              best_position = static_cast<int>(p);
            }
          }
        }
      }
    }
    if (best_robot < 0) break;  // nothing reachable is left
    Path& tour = tours[best_robot];
    lengths[best_robot] = longest + best_delta;              // l_i^min
    tour.insert(tour.begin() + best_position, best_vertex);  // line 25
    in_u[best_vertex] = 0;                                   // line 26
    --remaining;
  }
  OfflinePlan plan;
  plan.starts = starts;
  finishPostInsertion(&plan, std::move(tours), remaining, paths);
  return plan;
}

OfflinePlan planGreedyFloydWarshallFast(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                                        const ShortestPathSource& paths) {
  checkStarts(graph, starts, "planGreedyFloydWarshallFast");
  if (const AllPairsPaths* matrix = dynamic_cast<const AllPairsPaths*>(&paths)) {
    const std::vector<int> dense = denseIndexTable(graph);
    auto dist = [matrix, &dense](VertexId u, VertexId v) -> long { return matrix->denseDistance(dense[u], dense[v]); };
    return fastGreedy(graph, starts, dist, paths);
  }
  auto dist = [&paths](VertexId u, VertexId v) -> long { return paths.distance(u, v); };
  return fastGreedy(graph, starts, dist, paths);
}

}  // namespace swarm_coverage
