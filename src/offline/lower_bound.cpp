#include "swarm_coverage/offline/lower_bound.h"

#include <algorithm>
#include <deque>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "swarm_coverage/core/bfs_distances.h"
#include "swarm_coverage/offline/offline_plan.h"

namespace swarm_coverage {
namespace {

/// The colour class of vertex v, (row + col) mod 2: every edge of the grid joins the two classes.
int colourOf(const NavigationGraph& graph, VertexId v) { return (graph.map().rowOf(v) + graph.map().colOf(v)) % 2; }

/// The even value ceil(count / robots) + 1 (0 when count <= 0): parts (a) and (e).
int evenCountingBound(long count, long robots) {
  if (count <= 0) return 0;
  long bound = (count + robots - 1) / robots + 1;
  if (bound % 2 != 0) ++bound;
  return static_cast<int>(bound);
}

/// Maximum flow by Dinic's algorithm on a small network (integer capacities).
class MaxFlow {
 public:
  explicit MaxFlow(int nodes) : first_(static_cast<std::size_t>(nodes), -1), level_(nodes), next_edge_(nodes) {}

  void addEdge(int from, int to, long capacity) {
    edges_.push_back({to, first_[from], capacity});
    first_[from] = static_cast<int>(edges_.size()) - 1;
    edges_.push_back({from, first_[to], 0});
    first_[to] = static_cast<int>(edges_.size()) - 1;
  }

  long run(int source, int sink) {
    long total = 0;
    while (levels(source, sink)) {
      next_edge_ = first_;
      for (long pushed; (pushed = push(source, sink, std::numeric_limits<long>::max())) > 0;) total += pushed;
    }
    return total;
  }

 private:
  struct Edge {
    int to;
    int next;
    long capacity;
  };

  bool levels(int source, int sink) {
    std::fill(level_.begin(), level_.end(), -1);
    std::deque<int> queue{source};
    level_[source] = 0;
    while (!queue.empty()) {
      const int u = queue.front();
      queue.pop_front();
      for (int e = first_[u]; e >= 0; e = edges_[e].next) {
        if (edges_[e].capacity > 0 && level_[edges_[e].to] < 0) {
          level_[edges_[e].to] = level_[u] + 1;
          queue.push_back(edges_[e].to);
        }
      }
    }
    return level_[sink] >= 0;
  }

  long push(int u, int sink, long limit) {
    if (u == sink) return limit;
    for (int& e = next_edge_[u]; e >= 0; e = edges_[e].next) {
      Edge& edge = edges_[e];
      if (edge.capacity <= 0 || level_[edge.to] != level_[u] + 1) continue;
      const long pushed = push(edge.to, sink, std::min(limit, edge.capacity));
      if (pushed > 0) {
        edge.capacity -= pushed;
        edges_[e ^ 1].capacity += pushed;
        return pushed;
      }
    }
    return 0;
  }

  std::vector<Edge> edges_;
  std::vector<int> first_;
  std::vector<int> level_;
  std::vector<int> next_edge_;
};

/// The demands of the flow test of parts (f) and (h): per item, its starts nearest first, with their distances.
struct ReachDemands {
  struct Item {
    std::vector<std::pair<int, int>> starts;  ///< (distance, start index), nearest first
    long units;                               ///< 1 for a vertex, e(C) for a cut pair (h)
    int margin;                               ///< 0 for a vertex; 1 for a cut pair: eligible within L / 2 - 1
  };
  std::vector<Item> items;
  long needed = 0;  ///< the sum of the units
};

/// Parts (f), (h): true when every item's units can be given to robots whose start lies within `limit` / 2 -
/// margin of it, each robot getting at most `limit` - 1 (robots sharing a start pooled). Items with the same set
/// of eligible starts form one node of the flow network.
bool reachFeasible(const ReachDemands& demands, const std::vector<long>& robots_at, int limit) {
  const int radius = limit / 2;
  const int k = static_cast<int>(robots_at.size());
  std::map<std::vector<int>, long> groups;  // eligible starts (sorted) -> units
  std::vector<int> eligible;
  for (const auto& item : demands.items) {
    eligible.clear();
    for (const auto& entry : item.starts) {
      if (entry.first > radius - item.margin) break;
      eligible.push_back(entry.second);
    }
    if (eligible.empty()) return false;
    std::sort(eligible.begin(), eligible.end());
    groups[eligible] += item.units;
  }
  const int source = 0;
  const int sink = 1;
  const int first_start = 2;
  const int first_group = first_start + k;
  MaxFlow flow(first_group + static_cast<int>(groups.size()));
  for (int j = 0; j < k; ++j) flow.addEdge(first_start + j, sink, robots_at[j] * (limit - 1));
  int node = first_group;
  for (const auto& group : groups) {
    flow.addEdge(source, node, group.second);
    for (int j : group.first) flow.addEdge(node, first_start + j, group.second);
    ++node;
  }
  return flow.run(source, sink) >= demands.needed;
}

/// An even limit >= `from` that `feasible` accepts, by galloping up from `from` and then bisection: either `from`
/// or one whose predecessor (limit - 2) was tested and failed. When the test is monotone (passing at a limit, it
/// passes at every larger one) it is the least passing limit. `most` [moves / 2]: a limit at which it passes.
template <class Feasible>
int leastEvenLimit(long most, int from, Feasible feasible) {
  // In units of 2 moves.
  long low = std::max(1, from / 2);
  long high = low;
  for (long step = 1; !feasible(static_cast<int>(2 * high)); step *= 2) {
    if (high >= most) return 0;  // cannot happen: feasible at `most`
    low = high + 1;
    high = std::min(most, high + step);
  }
  while (low < high) {
    const long middle = low + (high - low) / 2;
    if (feasible(static_cast<int>(2 * middle))) {
      high = middle;
    } else {
      low = middle + 1;
    }
  }
  return static_cast<int>(2 * low);
}

/// The least even limit >= `from` that reachFeasible accepts (0 when nothing is to be covered).
int leastReachLimit(const ReachDemands& demands, const std::vector<long>& robots_at, long most, int from) {
  if (demands.items.empty()) return 0;
  return leastEvenLimit(most, from, [&](int limit) { return reachFeasible(demands, robots_at, limit); });
}

/// Part (j): the slots of colour `colour` that a closed walk of length <= `limit` from a start of colour
/// `start_colour` has at distance >= d >= 1 from its start: limit / 2, less the slots of that colour among the
/// 2 d - 1 it spends nearer (one at each distance 0 .. d-1 on the way out, d-1 .. 1 on the way back).
long layerSlots(int limit, int start_colour, int colour, int d) {
  const int parity = start_colour ^ colour;        // the distances whose vertices have `colour`
  auto withParity = [parity](int low, int high) {  // the integers of [low, high] of that parity
    const int first = low + ((low % 2) != parity ? 1 : 0);
    return first > high ? 0 : (high - first) / 2 + 1;
  };
  return limit / 2 - withParity(0, d - 1) - withParity(1, d - 1);
}

/// At most this many layers per start in the flow of (j): deeper starts share a layer between several distances
/// (a vertex goes to the deepest layer not beyond its distance, which only drops constraints).
constexpr int kMaxLayers = 16;
/// Part (j) is left out (0) when one of its networks would have more (vertex, start) edges than this: a work cap
/// (about 0.1 s on a 2-core Xeon at this size; on the 256x256 city maps with 50 robots it would take seconds).
constexpr long kMaxLayerPairs = 60000;

/// The outcome of the flow test of (j) at one limit.
enum class LayerTest { kPasses, kFails, kTooLarge };

/// The data of the flow test of part (j).
struct LayeredReach {
  const std::vector<long>& robots_at;             ///< robots per distinct start
  const std::vector<std::vector<int>>& distance;  ///< per distinct start, by cell id (-1: unreachable)
  std::vector<int> start_colour;                  ///< per distinct start
  std::vector<VertexId> demand[2];                ///< the non-start vertices reachable from a start, per colour
};

/// Part (j): true when, for both colours X, every non-start vertex of colour X can be given to a robot whose
/// walk may visit it, each robot of start s getting at most layerSlots(limit, colour(s), X, d) of the vertices at
/// distance >= d from s, for every layer distance d (every d >= 1 when s has at most kMaxLayers of them; nested sets:
/// a chain of layer nodes per start).
LayerTest layeredReachTest(const LayeredReach& data, int limit) {
  const int half = limit / 2;
  const int k = static_cast<int>(data.robots_at.size());
  for (int colour = 0; colour < 2; ++colour) {
    const std::vector<VertexId>& demand = data.demand[colour];
    if (demand.empty()) continue;
    // Layer distances by start colour (they depend on nothing else): 1 = l[0] < l[1] < ... <= the deepest
    // distance with a slot of `colour`.
    std::vector<int> layers_for[2];
    for (int start_colour = 0; start_colour < 2; ++start_colour) {
      int depth = 0;
      while (depth < half && layerSlots(limit, start_colour, colour, depth + 1) > 0) ++depth;
      const int layers = std::min(depth, kMaxLayers);
      for (int i = 0; i < layers; ++i) {
        const int d = layers == depth ? i + 1 : 1 + static_cast<int>(static_cast<long>(i) * (depth - 1) / (layers - 1));
        layers_for[start_colour].push_back(d);
      }
    }
    auto layerAt = [&](int j) -> const std::vector<int>& { return layers_for[data.start_colour[j]]; };
    // True when the walks from start j may put a vertex of `colour` at distance d (no slot of it farther out).
    auto reaches = [&](int j, int d) { return d >= 1 && !layerAt(j).empty() && d <= layerAt(j).back(); };
    std::vector<int> first_node(k, 0);
    int nodes = 2;
    for (int j = 0; j < k; ++j) {
      first_node[j] = nodes;
      nodes += static_cast<int>(layerAt(j).size());
    }
    const int first_vertex = nodes;
    long pairs = 0;  // the (vertex, start) edges of the network
    for (VertexId v : demand) {
      for (int j = 0; j < k; ++j) pairs += reaches(j, data.distance[j][v]) ? 1 : 0;
    }
    if (pairs > kMaxLayerPairs) return LayerTest::kTooLarge;
    MaxFlow flow(first_vertex + static_cast<int>(demand.size()));
    const int source = 0;
    const int sink = 1;
    for (int j = 0; j < k; ++j) {
      int from = source;
      const std::vector<int>& layer_at = layerAt(j);
      for (std::size_t i = 0; i < layer_at.size(); ++i) {
        const int node = first_node[j] + static_cast<int>(i);
        flow.addEdge(from, node, data.robots_at[j] * layerSlots(limit, data.start_colour[j], colour, layer_at[i]));
        from = node;
      }
    }
    for (std::size_t n = 0; n < demand.size(); ++n) {
      const int node = first_vertex + static_cast<int>(n);
      bool eligible = false;
      for (int j = 0; j < k; ++j) {
        const int d = data.distance[j][demand[n]];
        if (!reaches(j, d)) continue;
        const std::vector<int>& layer_at = layerAt(j);
        // the deepest layer at a distance <= d
        const auto layer = std::upper_bound(layer_at.begin(), layer_at.end(), d) - layer_at.begin() - 1;
        flow.addEdge(first_node[j] + static_cast<int>(layer), node, 1);
        eligible = true;
      }
      if (!eligible) return LayerTest::kFails;
      flow.addEdge(node, sink, 1);
    }
    if (flow.run(source, sink) < static_cast<long>(demand.size())) return LayerTest::kFails;
  }
  return LayerTest::kPasses;
}

/// Parts (f) and (h) of closedWalkLowerBound: *reach is the least even limit >= `from` passing the test of (f),
/// *with_revisits the least one >= max(*reach, `from_revisits`) passing the test of (h) (0 when nothing is to be
/// covered).
void reachBounds(const NavigationGraph& graph, const std::vector<VertexId>& starts, const std::vector<int>& nearest,
                 const CutVertexRevisits& cuts, int from, int from_revisits, int* reach, int* with_revisits,
                 int* layered) {
  std::vector<VertexId> distinct = starts;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  const int k = static_cast<int>(distinct.size());
  std::vector<long> robots_at(distinct.size(), 0);
  for (VertexId s : starts) ++robots_at[std::lower_bound(distinct.begin(), distinct.end(), s) - distinct.begin()];
  std::vector<std::vector<int>> distance;
  for (VertexId s : distinct) distance.push_back(bfsDistances(graph, s));
  auto nearestStarts = [&](VertexId v) {
    std::vector<std::pair<int, int>> list;
    for (int j = 0; j < k; ++j) {
      if (distance[j][v] >= 0) list.emplace_back(distance[j][v], j);
    }
    std::sort(list.begin(), list.end());
    return list;
  };
  ReachDemands demands;
  LayeredReach layers{robots_at, distance, {}, {}};
  for (VertexId s : distinct) layers.start_colour.push_back(colourOf(graph, s));
  for (VertexId v : graph.vertices()) {
    if (nearest[v] < 0 || std::binary_search(distinct.begin(), distinct.end(), v)) continue;
    demands.items.push_back({nearestStarts(v), 1, 0});
    ++demands.needed;
    layers.demand[colourOf(graph, v)].push_back(v);
  }
  // Feasible at 2 (|V| + R) moves: every radius covers each component, one robot's capacity every unit.
  const long most = std::max<long>(1, graph.vertexCount() + cuts.total);
  *reach = leastReachLimit(demands, robots_at, most, from);
  *layered = 0;
  if (!demands.items.empty()) {
    bool too_large = false;
    const int least = leastEvenLimit(most, std::max(from, *reach), [&](int limit) {
      const LayerTest test = layeredReachTest(layers, limit);
      too_large = too_large || test == LayerTest::kTooLarge;
      return test != LayerTest::kFails;  // a network too large ends the search (its result is dropped)
    });
    *layered = too_large ? 0 : least;
  }
  if (cuts.at.empty() && cuts.at_starts.empty()) {  // the same test: (f) passes at every limit above *reach
    *with_revisits = *reach == 0 ? 0 : std::max(*reach, from_revisits);
    return;
  }
  for (const auto* list : {&cuts.at, &cuts.at_starts}) {
    for (const auto& cut : *list) {
      demands.items.push_back({nearestStarts(cut.first), cut.second, 1});
      demands.needed += cut.second;
    }
  }
  *with_revisits = leastReachLimit(demands, robots_at, most, std::max(*reach, from_revisits));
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
    if (!distinct.count(v)) ++colour_count[colourOf(graph, v)];
    farthest = std::max(farthest, nearest[v]);
  }
  CoverageLowerBound bound;
  const long others = reachable - static_cast<long>(distinct.size());
  bound.counting = evenCountingBound(others, robots);
  bound.pendant_bridges = others > 0 ? countPendantBridges(graph, starts) : 0;
  bound.dead_end = evenCountingBound(others + bound.pendant_bridges, robots);
  const CutVertexRevisits cuts = others > 0 ? cutVertexRevisits(graph, starts) : CutVertexRevisits();
  bound.cut_revisits = static_cast<int>(cuts.total);
  bound.cut_vertex = evenCountingBound(others + cuts.total, robots);
  const long larger_colour = std::max(colour_count[0], colour_count[1]);
  bound.colour = static_cast<int>(2 * ((larger_colour + robots - 1) / robots));
  const long larger_with_revisits =
      std::max(colour_count[0] + cuts.colour_extra[0], colour_count[1] + cuts.colour_extra[1]);
  bound.cut_colour = static_cast<int>(2 * ((larger_with_revisits + robots - 1) / robots));
  bound.distance = 2 * farthest;
  const int others_bound = std::max({bound.counting, bound.dead_end, bound.colour, bound.distance});
  reachBounds(graph, starts, nearest, cuts, others_bound, std::max(others_bound, bound.cut_vertex), &bound.reach,
              &bound.reach_revisits, &bound.reach_layers);
  bound.previous = std::max(others_bound, bound.reach);
  bound.value =
      std::max({bound.previous, bound.cut_vertex, bound.cut_colour, bound.reach_revisits, bound.reach_layers});
  bound.kind =
      "closed-walk: max(even ceil((|V|-k)/N) + 1, even ceil((|V|-k+|pendant bridges|)/N) + 1, "
      "even ceil((|V|-k+cut-vertex revisits)/N) + 1, 2 ceil(max(|B-S|,|W-S|)/N) (+ cut revisits per colour), "
      "2 max_v min_i d(s_i, v), "
      "least even L with a flow of |V|-k (+ cut-vertex revisits) to robots within L/2 taking <= L-1 each, "
      "least even L with a flow per colour to robots taking <= L/2 - (slots nearer than d) beyond each distance d)";
  return bound;
}

/// Iterative depth-first search of every component that holds a start, each from its first start in `starts`, with
/// Tarjan's low links: `entered[v]` is v's entry time (-1: never reached) and `low[v]` the least entry time reachable
/// from v's subtree by one back edge. Calls `enter(v)` when v is reached, `finishChild(c, p)` when the subtree of c,
/// a child of p, is done (low[c] is then final and low[p] already lowered by it), and `finishRoot(r)` when the
/// component of root r is done. A 4-connected grid has no parallel edges, so the parent is the one edge not to
/// take back.
template <class Enter, class FinishChild, class FinishRoot>
void depthFirstWithLowLinks(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                            std::vector<int>* entered, std::vector<int>* low, Enter enter, FinishChild finishChild,
                            FinishRoot finishRoot) {
  struct Frame {
    VertexId v;
    VertexId parent;
    int next;  // index of the next neighbour to look at
  };
  std::vector<int>& in = *entered;
  std::vector<int>& lo = *low;
  int clock = 0;
  for (VertexId root : starts) {
    if (in[root] >= 0) continue;
    std::vector<Frame> stack{{root, -1, 0}};
    in[root] = lo[root] = clock++;
    enter(root);
    while (!stack.empty()) {
      Frame& top = stack.back();
      const VertexRange next = graph.neighbours(top.v);
      if (top.next < next.size()) {
        const VertexId w = next[top.next++];
        if (w == top.parent) continue;
        if (in[w] >= 0) {
          lo[top.v] = std::min(lo[top.v], in[w]);
          continue;
        }
        in[w] = lo[w] = clock++;
        enter(w);
        stack.push_back({w, top.v, 0});
        continue;
      }
      const Frame done = top;
      stack.pop_back();
      if (done.parent < 0) {
        finishRoot(done.v);
        continue;
      }
      lo[done.parent] = std::min(lo[done.parent], lo[done.v]);
      finishChild(done.v, done.parent);
    }
  }
}

/// The arrays every low-link search from the starts keeps per vertex.
struct StartSearchState {
  StartSearchState(const NavigationGraph& graph, const std::vector<VertexId>& starts)
      : is_start(graph.cellCount(), 0),
        entered(graph.cellCount(), -1),
        low(graph.cellCount(), 0),
        starts_below(graph.cellCount(), 0) {
    for (VertexId s : starts) is_start[s] = 1;
  }
  std::vector<char> is_start;
  std::vector<int> entered;       ///< depthFirstWithLowLinks' entry times
  std::vector<int> low;           ///< ... and low links
  std::vector<int> starts_below;  ///< distinct starts in the depth-first subtree
};

}  // namespace

int countPendantBridges(const NavigationGraph& graph, const std::vector<VertexId>& starts) {
  checkStarts(graph, starts, "countPendantBridges");
  StartSearchState t(graph, starts);
  int count = 0;
  // A tree edge (p, c) is a bridge when low[c] > entered[p]. The root is a start, so a bridge's start-free side, if
  // any, is always the child's subtree.
  depthFirstWithLowLinks(
      graph, starts, &t.entered, &t.low, [&](VertexId v) { t.starts_below[v] = t.is_start[v]; },
      [&](VertexId c, VertexId p) {
        t.starts_below[p] += t.starts_below[c];
        if (t.low[c] > t.entered[p] && t.starts_below[c] == 0 && !t.is_start[p]) ++count;
      },
      [](VertexId) {});
  return count;
}

CutVertexRevisits cutVertexRevisits(const NavigationGraph& graph, const std::vector<VertexId>& starts) {
  checkStarts(graph, starts, "cutVertexRevisits");
  StartSearchState state(graph, starts);
  const std::vector<char>& is_start = state.is_start;
  const std::vector<int>& entered = state.entered;
  const std::vector<int>& low = state.low;
  std::vector<int>& starts_below = state.starts_below;
  const int cells = graph.cellCount();
  std::vector<long> size(cells, 0);        // vertices in the depth-first subtree
  std::vector<long> pending(cells, 0);     // sum of E over the outermost pairs inside the subtree
  std::vector<long> even_below(cells, 0);  // vertices of colour 0 ((row + col) even) in the subtree
  std::vector<long> pending_colour[2] = {std::vector<long>(cells, 0), std::vector<long>(cells, 0)};  // (i) sums
  std::vector<long> at_start(cells, 0);  // sum of e(C) over the start pairs of each start
  std::vector<long> robots_at(cells, 0);
  for (VertexId s : starts) ++robots_at[s];
  CutVertexRevisits result;
  // A child c of p whose subtree has low[c] >= entered[p] is one component of G - p; it holds no start when
  // starts_below[c] == 0 (the root's side holds the root).
  depthFirstWithLowLinks(
      graph, starts, &state.entered, &state.low,
      [&](VertexId v) {
        starts_below[v] = is_start[v];
        size[v] = 1;
        even_below[v] = colourOf(graph, v) == 0;
      },
      [&](VertexId c, VertexId p) {
        starts_below[p] += starts_below[c];
        size[p] += size[c];
        even_below[p] += even_below[c];
        if (low[c] >= entered[p] && starts_below[c] == 0) {
          long revisits = 1 + pending[c];
          if ((size[c] + revisits) % 2 != 0) ++revisits;  // T(C) = |C| + E(C) is even
          const long like_v = colourOf(graph, p) == 0 ? even_below[c] : size[c] - even_below[c];
          revisits = std::max(revisits, 2 * std::max(like_v + 1, size[c] - like_v) - size[c]);  // colours
          if (is_start[p]) {  // a start pair: its own revisits are pooled per start, the nested ones stay outermost
            at_start[p] += revisits - pending[c];
            pending[p] += pending[c];
          } else {
            result.at.emplace_back(p, static_cast<int>(revisits - pending[c]));
            pending[p] += revisits;
          }
          const long half = (size[c] + revisits) / 2;  // arrivals of each colour in the excursions, at least
          pending_colour[0][p] += half - even_below[c];
          pending_colour[1][p] += half - (size[c] - even_below[c]);
        } else {
          pending[p] += pending[c];
          for (int colour = 0; colour < 2; ++colour) pending_colour[colour][p] += pending_colour[colour][c];
        }
      },
      [&](VertexId root) {
        result.total += pending[root];
        for (int colour = 0; colour < 2; ++colour) result.colour_extra[colour] += pending_colour[colour][root];
      });
  for (VertexId s : starts) {
    if (at_start[s] > robots_at[s]) {  // each robot at s makes at most one of them its last move
      result.at_starts.emplace_back(s, static_cast<int>(at_start[s] - robots_at[s]));
      result.total += at_start[s] - robots_at[s];
    }
    at_start[s] = 0;  // counted once per distinct start
  }
  return result;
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
