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

/// Regrowths per balancing iteration (each O(|V| log N)).
constexpr int kBalancingRounds = 24;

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
  const int iterations = std::max(1, options.balance_iterations);
  std::vector<double> weights(robots, 1.0);
  std::vector<RegionTour> best;
  std::vector<std::vector<VertexId>> best_regions;
  long best_max = -1;
  // Tour length per region vertex, measured on the last planned partition (1 before any).
  std::vector<double> ratio(robots, 1.0);
  for (int iteration = 0; iteration < iterations; ++iteration) {
    if (iteration > 0 && secondsSince(begin) > 0.5 * options.time_limit_s) break;
    // Cheap inner balancing: regrow with weights corrected until the predicted lengths ratio_i * |R_i| are
    // as even as the growth allows; keep the partition with the smallest predicted maximum.
    std::vector<std::vector<VertexId>> regions;
    double best_predicted = -1.0;
    for (int inner = 0; inner < kBalancingRounds; ++inner) {
      std::vector<std::vector<VertexId>> candidate = growBalancedRegions(graph, starts, weights);
      std::vector<double> predicted(robots);
      double predicted_max = 0.0;
      double predicted_sum = 0.0;
      for (int i = 0; i < robots; ++i) {
        predicted[i] = ratio[i] * static_cast<double>(candidate[i].size());
        predicted_max = std::max(predicted_max, predicted[i]);
        predicted_sum += predicted[i];
      }
      if (best_predicted < 0.0 || predicted_max < best_predicted) {
        best_predicted = predicted_max;
        regions = std::move(candidate);
      }
      const double mean = predicted_sum / robots;
      for (int i = 0; i < robots; ++i) {
        if (predicted[i] > 0.0) weights[i] *= std::max(0.5, std::min(2.0, std::pow(mean / predicted[i], 0.7)));
      }
    }
    std::vector<RegionTour> tours;
    long longest = 0;
    for (int i = 0; i < robots; ++i) {
      tours.push_back(planRegion(graph, regions[i], starts[i], 0.0, options.seed));
      longest = std::max(longest, tours.back().length);
      if (tours.back().length > 0) ratio[i] = static_cast<double>(tours.back().length) / regions[i].size();
    }
    if (best_max < 0 || longest < best_max) {
      best_max = longest;
      best = tours;
      best_regions = regions;
    }
  }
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
