#include "swarm_coverage/offline/partition_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "swarm_coverage/core/bfs_distances.h"
#include "swarm_coverage/core/floyd_warshall.h"
#include "swarm_coverage/offline/shortest_path_source.h"

namespace swarm_coverage {
namespace {

using Clock = std::chrono::steady_clock;

/// Regions up to this factor above the mean size are left as grown (cell moves make ragged regions).
constexpr double kRebalanceTolerance = 1.03;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void checkStarts(const NavigationGraph& graph, const std::vector<VertexId>& starts, const char* who) {
  if (starts.empty()) throw std::invalid_argument(std::string(who) + ": no robots");
  for (VertexId s : starts) {
    if (!graph.isVertex(s)) {
      throw std::invalid_argument(std::string(who) + ": start " + std::to_string(s) + " is not a free cell");
    }
  }
}

/// One region's closed tour on the subgraph induced by the region.
struct RegionTour {
  Path tour;
  Path walk;
  long length = 0;
};

NavigationGraph inducedGraph(const NavigationGraph& graph, const std::vector<VertexId>& region) {
  GridMap map(graph.map().width(), graph.map().height(), true);
  map.setCellSize(graph.map().cellSize());
  for (VertexId v : region) map.setBlocked(v, false);
  return NavigationGraph(map);
}

RegionTour planRegion(const NavigationGraph& graph, const std::vector<VertexId>& region, VertexId start,
                      double search_seconds, std::uint32_t seed) {
  const NavigationGraph sub = inducedGraph(graph, region);
  if (sub.vertexCount() > kMaxRegionMatrixVertices) {
    // Too large for one matrix: split into sub-regions seeded at the start and at farthest points, and chain
    // their closed tours through the start.
    const int parts = (sub.vertexCount() + kMaxRegionMatrixVertices - 1) / kMaxRegionMatrixVertices + 1;
    const std::vector<VertexId> seeds = farthestPointStarts(sub, parts, start);
    const std::vector<std::vector<VertexId>> pieces = growBalancedRegions(sub, seeds, std::vector<double>(parts, 1.0));
    const ShortestPathTree from_start = bfsTree(sub, start);
    RegionTour result;
    for (int j = 0; j < parts; ++j) {
      const RegionTour piece = planRegion(sub, pieces[j], seeds[j], search_seconds / parts, seed + j);
      const Path there = from_start.pathTo(seeds[j]);  // start .. seed
      Path walk = there;
      walk.insert(walk.end(), piece.walk.begin() + 1, piece.walk.end());
      walk.insert(walk.end(), there.rbegin() + 1, there.rend());  // seed .. start
      if (result.walk.empty()) {
        result.walk = walk;
        result.tour = piece.tour;
      } else {
        result.walk.insert(result.walk.end(), walk.begin() + 1, walk.end());
        result.tour.insert(result.tour.end(), piece.tour.begin(), piece.tour.end());
        result.tour.push_back(start);
      }
    }
    result.length = pathLength(result.walk);
    return result;
  }
  const AllPairsPaths paths(sub);
  OfflinePlan plan = planGreedyFloydWarshallFast(sub, {start}, paths);
  LocalSearchOptions options;
  options.time_limit_s = search_seconds;
  options.seed = seed;
  options.perturb = search_seconds > 0.0;
  options.max_rounds = 200 + 20 * sub.vertexCount();  // small regions stop long before the budget
  improveTours(&plan.tours, paths, options);
  RegionTour result;
  result.tour = plan.tours[0];
  result.walk = expandTour(result.tour, paths);
  result.length = pathLength(result.walk);
  return result;
}

/// True when removing `v` from the region `inside` describes keeps the region connected, by the local test
/// of digital topology: the region's 4-neighbours of v all lie on one run of region cells around v's 3x3 ring
/// (consecutive ring cells are 4-adjacent, so a path through v can go round it instead). Sufficient, not
/// necessary.
template <class Inside>
bool isSimplePoint(const GridMap& map, VertexId v, const Inside& inside) {
  static const int kRing[8][2] = {{-1, -1}, {-1, 0}, {-1, 1}, {0, 1}, {1, 1}, {1, 0}, {1, -1}, {0, -1}};
  const int r = map.rowOf(v);
  const int c = map.colOf(v);
  bool in[8];
  int count = 0;
  for (int k = 0; k < 8; ++k) {
    const int rr = r + kRing[k][0];
    const int cc = c + kRing[k][1];
    in[k] = map.contains(rr, cc) && inside(map.idOf(rr, cc));
    count += in[k] ? 1 : 0;
  }
  if (count == 8) return true;
  // Label runs of consecutive region cells, starting after a gap so that no run wraps around.
  int first_gap = 0;
  while (in[first_gap]) ++first_gap;
  int run_of[8];
  int run = -1;
  for (int step = 1; step <= 8; ++step) {
    const int k = (first_gap + step) % 8;
    if (in[k] && !in[(k + 7) % 8]) ++run;
    run_of[k] = in[k] ? run : -1;
  }
  int neighbour_run = -1;
  for (int k = 1; k < 8; k += 2) {  // the 4-neighbours: up, right, down, left
    if (!in[k]) continue;
    if (neighbour_run >= 0 && run_of[k] != neighbour_run) return false;
    neighbour_run = run_of[k];
  }
  return true;
}

/// Moves boundary cells from the region with the largest load (ratio_i * |R_i|) to its least loaded
/// neighbouring region while that load exceeds `tolerance` times the mean, the move lowers the pair's maximum
/// and both regions stay connected (isSimplePoint); starts never move. Fixes what growth cannot: a region sealed in by
/// its neighbours early.
void rebalanceRegions(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                      const std::vector<double>& ratio, double tolerance, std::vector<std::vector<VertexId>>* regions,
                      long max_moves) {
  const int robots = static_cast<int>(starts.size());
  const GridMap& map = graph.map();
  std::vector<int> owner(graph.cellCount(), -1);
  std::vector<char> is_start(graph.cellCount(), 0);
  for (VertexId s : starts) is_start[s] = 1;
  std::vector<std::vector<VertexId>> members(robots);  // lazily deleted: check owner
  std::vector<long> size(robots, 0);
  for (int i = robots - 1; i >= 0; --i) {
    for (VertexId v : (*regions)[i]) {
      if (owner[v] >= 0) --size[owner[v]];
      owner[v] = i;  // shared starts end with the smallest robot index
      ++size[i];
      members[i].push_back(v);
    }
  }
  auto load = [&](int i) { return ratio[i] * static_cast<double>(size[i]); };
  double mean = 0.0;
  for (int i = 0; i < robots; ++i) mean += load(i) / robots;
  std::vector<char> stuck(robots, 0);
  for (long move = 0; move < max_moves; ++move) {
    int a = -1;
    for (int i = 0; i < robots; ++i) {
      if (!stuck[i] && (a < 0 || load(i) > load(a))) a = i;
    }
    if (a < 0 || load(a) <= tolerance * mean) break;  // cell moves make ragged regions: only fix outliers
    VertexId best_v = -1;
    int best_b = -1;
    auto inside_a = [&](VertexId u) { return owner[u] == a || u == starts[a]; };
    std::vector<VertexId> kept;
    for (VertexId v : members[a]) {
      if (owner[v] != a) continue;
      kept.push_back(v);
      if (is_start[v]) continue;
      int b = -1;
      for (VertexId w : graph.neighbours(v)) {
        const int o = owner[w];
        if (o >= 0 && o != a && (b < 0 || load(o) < load(b))) b = o;
      }
      if (b < 0 || load(b) + ratio[b] >= load(a)) continue;
      if (best_b >= 0 && load(b) >= load(best_b)) continue;
      if (!isSimplePoint(map, v, inside_a)) continue;
      best_v = v;
      best_b = b;
    }
    members[a] = std::move(kept);
    if (best_v < 0) {
      stuck[a] = 1;  // nothing can leave the most loaded region; try the next one
      continue;
    }
    owner[best_v] = best_b;
    --size[a];
    ++size[best_b];
    members[best_b].push_back(best_v);
    std::fill(stuck.begin(), stuck.end(), 0);
  }
  for (int i = 0; i < robots; ++i) {
    std::vector<VertexId> region;
    for (VertexId v : members[i]) {
      if (owner[v] == i) region.push_back(v);
    }
    region.push_back(starts[i]);
    std::sort(region.begin(), region.end());
    region.erase(std::unique(region.begin(), region.end()), region.end());
    (*regions)[i] = std::move(region);
  }
}

}  // namespace

std::vector<std::vector<VertexId>> growBalancedRegions(const NavigationGraph& graph,
                                                       const std::vector<VertexId>& starts,
                                                       const std::vector<double>& weights) {
  checkStarts(graph, starts, "growBalancedRegions");
  if (weights.size() != starts.size()) throw std::invalid_argument("growBalancedRegions: one weight per robot");
  for (double w : weights) {
    if (!(w > 0.0)) throw std::invalid_argument("growBalancedRegions: weights must be positive");
  }
  const int robots = static_cast<int>(starts.size());
  std::vector<int> owner(graph.cellCount(), -1);
  std::vector<std::vector<VertexId>> regions(robots);
  std::vector<std::queue<VertexId>> frontier(robots);
  std::vector<long> size(robots, 0);
  for (int i = 0; i < robots; ++i) {
    if (owner[starts[i]] < 0) {
      owner[starts[i]] = i;
      ++size[i];
    }
    regions[i].push_back(starts[i]);
    for (VertexId w : graph.neighbours(starts[i])) frontier[i].push(w);
  }
  // Regions by (size / weight, index); entries are refreshed lazily.
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> order;
  for (int i = 0; i < robots; ++i) order.emplace(size[i] / weights[i], i);
  while (!order.empty()) {
    const int i = order.top().second;
    order.pop();
    while (!frontier[i].empty() && owner[frontier[i].front()] >= 0) frontier[i].pop();
    if (frontier[i].empty()) continue;  // region i cannot grow any more
    const VertexId v = frontier[i].front();
    frontier[i].pop();
    owner[v] = i;
    ++size[i];
    regions[i].push_back(v);
    for (VertexId w : graph.neighbours(v)) {
      if (owner[w] < 0) frontier[i].push(w);
    }
    order.emplace(size[i] / weights[i], i);
  }
  for (std::vector<VertexId>& region : regions) std::sort(region.begin(), region.end());
  return regions;
}

std::vector<VertexId> farthestPointStarts(const NavigationGraph& graph, int count, VertexId first) {
  if (count < 1) throw std::invalid_argument("farthestPointStarts: count must be >= 1");
  if (graph.vertexCount() == 0) throw std::invalid_argument("farthestPointStarts: the graph has no vertex");
  if (first >= 0 && !graph.isVertex(first)) throw std::invalid_argument("farthestPointStarts: first is not a vertex");
  if (first < 0) {
    const Components components = graph.components();
    const int largest =
        static_cast<int>(std::max_element(components.size.begin(), components.size.end()) - components.size.begin());
    for (VertexId v : graph.vertices()) {
      if (components.label[v] == largest) {
        first = v;
        break;
      }
    }
  }
  std::vector<VertexId> chosen{first};
  std::vector<int> nearest = bfsDistances(graph, first);
  while (static_cast<int>(chosen.size()) < count) {
    VertexId farthest = first;
    for (VertexId v : graph.vertices()) {
      if (nearest[v] > nearest[farthest]) farthest = v;
    }
    chosen.push_back(farthest);
    const std::vector<int> row = bfsDistances(graph, farthest);
    for (VertexId v : graph.vertices()) {
      if (row[v] >= 0 && row[v] < nearest[v]) nearest[v] = row[v];
    }
  }
  return chosen;
}

OfflinePlan planPartitioned(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                            const PartitionOptions& options) {
  checkStarts(graph, starts, "planPartitioned");
  const Clock::time_point begin = Clock::now();
  const int robots = static_cast<int>(starts.size());
  // Balance region sizes: regrow with weights corrected towards the mean size and keep the most even
  // partition (its weights are the next round's start, so stuck regions cannot drive the weights away).
  std::vector<double> weights(robots, 1.0);
  std::vector<double> best_weights = weights;
  std::vector<std::vector<VertexId>> best_regions;
  long best_largest = -1;
  for (int round = 0; round < std::max(1, options.balance_iterations); ++round) {
    std::vector<std::vector<VertexId>> regions = growBalancedRegions(graph, starts, weights);
    long largest = 0;
    long total = 0;
    for (const std::vector<VertexId>& region : regions) {
      largest = std::max<long>(largest, static_cast<long>(region.size()));
      total += static_cast<long>(region.size());
    }
    if (best_largest < 0 || largest < best_largest) {
      best_largest = largest;
      best_regions = std::move(regions);
      best_weights = weights;
    } else {
      weights = best_weights;
    }
    const double mean = static_cast<double>(total) / robots;
    for (int i = 0; i < robots; ++i) {
      const double size = static_cast<double>(best_regions[i].size());
      weights[i] *= std::max(0.5, std::min(2.0, std::pow(mean / size, 0.7)));
    }
  }
  // Growth cannot shrink a region that sealed others in: move boundary cells towards the smaller neighbours.
  rebalanceRegions(graph, starts, std::vector<double>(robots, 1.0), kRebalanceTolerance, &best_regions,
                   graph.vertexCount());
  std::vector<RegionTour> best;
  for (int i = 0; i < robots; ++i) best.push_back(planRegion(graph, best_regions[i], starts[i], 0.0, options.seed));
  // Spend what is left of the budget on the longest tours first (ruin-and-recreate within each region).
  std::vector<int> by_length(robots);
  std::iota(by_length.begin(), by_length.end(), 0);
  std::stable_sort(by_length.begin(), by_length.end(), [&](int a, int b) { return best[a].length > best[b].length; });
  for (int rank = 0; rank < robots; ++rank) {
    const int i = by_length[rank];
    const double left = options.time_limit_s - secondsSince(begin);
    if (left <= 0.0 || best[i].tour.size() <= 3) continue;
    const double share = left / (robots - rank) * 0.9;
    RegionTour improved = planRegion(graph, best_regions[i], starts[i], share, options.seed + i);
    if (improved.length <= best[i].length) best[i] = std::move(improved);
  }
  OfflinePlan plan;
  plan.starts = starts;
  std::vector<char> visited(graph.cellCount(), 0);
  for (int i = 0; i < robots; ++i) {
    plan.tours.push_back(best[i].tour);
    plan.walks.push_back(best[i].walk);
    for (VertexId v : best[i].walk) visited[v] = 1;
  }
  for (VertexId v : graph.vertices()) plan.unvisited += visited[v] ? 0 : 1;
  plan.status = plan.unvisited == 0 ? PlanStatus::kComplete : PlanStatus::kStuck;
  return plan;
}

}  // namespace swarm_coverage
