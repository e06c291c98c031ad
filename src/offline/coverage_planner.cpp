#include "swarm_coverage/offline/coverage_planner.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <stdexcept>
#include <utility>

#include "swarm_coverage/offline/local_search.h"
#include "swarm_coverage/offline/partition_planner.h"
#include "swarm_coverage/offline/shortest_path_source.h"
#include "swarm_coverage/offline/tour_search.h"
#include "swarm_coverage/offline/tour_split.h"

namespace swarm_coverage {
namespace {

const std::vector<std::pair<const char*, PlannerAlgorithm>>& table() {
  static const std::vector<std::pair<const char*, PlannerAlgorithm>> kTable = {
      {"greedy-nn", PlannerAlgorithm::kGreedyNearestNeighbour},
      {"greedy-astar", PlannerAlgorithm::kGreedyAStar},
      {"greedy-fw", PlannerAlgorithm::kGreedyFloydWarshall},
      {"greedy-fw-fast", PlannerAlgorithm::kGreedyFloydWarshallFast},
      {"improved", PlannerAlgorithm::kImproved},
      {"partition", PlannerAlgorithm::kPartition},
  };
  return kTable;
}

void requireMatrixSize(const NavigationGraph& graph, PlannerAlgorithm algorithm) {
  if (graph.vertexCount() > kMaxAllPairsVertices) {
    throw std::invalid_argument("planner '" + algorithmName(algorithm) +
                                "' needs all-pairs distances and accepts at most " +
                                std::to_string(kMaxAllPairsVertices) + " free cells (this map has " +
                                std::to_string(graph.vertexCount()) + "); use 'partition'");
  }
}

/// Sorted tour lengths, longest first (the leximax key of local_search.h).
std::vector<long> leximaxKey(const std::vector<Path>& tours, const ShortestPathSource& paths) {
  std::vector<long> key;
  for (const Path& tour : tours) key.push_back(tourLength(tour, paths));
  std::sort(key.begin(), key.end(), std::greater<long>());
  return key;
}

/// True when there are several robots and all share one start.
bool sharedStart(const std::vector<VertexId>& starts) {
  return starts.size() > 1 && std::all_of(starts.begin(), starts.end(), [&](VertexId s) { return s == starts[0]; });
}

/// Route first, cluster second (tour_split.h): one robot's greedy walk, reduced to first visits and shortened
/// by improveSingleTour, cut optimally into starts.size() tours.
std::vector<Path> splitGiantTour(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                                 const ShortestPathSource& paths, const PlannerOptions& options, double budget_s) {
  const OfflinePlan single = planGreedyFloydWarshallFast(graph, {starts[0]}, paths);
  const Path& walk = single.walks.at(0);
  std::vector<bool> seen(graph.vertices().size(), false);  // by dense index
  Path giant{starts[0]};
  seen[static_cast<std::size_t>(graph.denseIndex(starts[0]))] = true;
  for (VertexId v : walk) {
    const std::size_t index = static_cast<std::size_t>(graph.denseIndex(v));
    if (seen[index]) continue;
    seen[index] = true;
    giant.push_back(v);
  }
  giant.push_back(starts[0]);
  const AllPairsPaths* matrix = dynamic_cast<const AllPairsPaths*>(&paths);
  if (matrix != nullptr && giant.size() > 3) {
    TourSearchOptions tour;
    tour.time_limit_s = budget_s;
    tour.max_kicks = 20L * static_cast<long>(giant.size());  // deterministic on small maps
    tour.seed = options.seed;
    improveSingleTour(&giant, *matrix, tour);
  }
  std::vector<Path> best = splitClosedTour(giant, static_cast<int>(starts.size()), paths);
  std::reverse(giant.begin(), giant.end());  // the other direction cuts at other places
  std::vector<Path> other = splitClosedTour(giant, static_cast<int>(starts.size()), paths);
  if (leximaxKey(other, paths) < leximaxKey(best, paths)) best.swap(other);
  return best;
}

/// Greedy + local search; with several robots also partition-first + local search, and with a shared start
/// also giant-tour split + local search, keeping the best (leximax). Stops searching once the longest tour
/// meets `bound` (it cannot get shorter).
OfflinePlan planImproved(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                         const ShortestPathSource& paths, const PlannerOptions& options, int bound) {
  const auto began = std::chrono::steady_clock::now();
  OfflinePlan greedy = planGreedyFloydWarshallFast(graph, starts, paths);
  LocalSearchOptions search;
  search.seed = options.seed;
  search.target_max = bound;
  search.max_rounds = 100 + 10 * graph.vertexCount();  // small maps finish well before the budget
  search.time_limit_s = starts.size() > 1 ? 0.4 * options.time_limit_s : options.time_limit_s;
  improveTours(&greedy.tours, paths, search);
  const bool complete = greedy.status == PlanStatus::kComplete;
  if (starts.size() > 1 && complete && leximaxKey(greedy.tours, paths)[0] > bound) {
    PartitionOptions partition;
    partition.time_limit_s = 0.2 * options.time_limit_s;
    partition.balance_iterations = 8;
    partition.seed = options.seed;
    OfflinePlan regions = planPartitioned(graph, starts, partition);
    improveTours(&regions.tours, paths, search);
    if (leximaxKey(regions.tours, paths) < leximaxKey(greedy.tours, paths)) greedy.tours = regions.tours;
  }
  // The split gets what is left of the budget (the searches above end early on small maps).
  const double left_s =
      0.95 * options.time_limit_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  if (sharedStart(starts) && complete && left_s > 0.0 && leximaxKey(greedy.tours, paths)[0] > bound) {
    std::vector<Path> pieces = splitGiantTour(graph, starts, paths, options, 0.2 * left_s);
    search.time_limit_s = 0.8 * left_s;
    improveTours(&pieces, paths, search);
    if (leximaxKey(pieces, paths) < leximaxKey(greedy.tours, paths)) greedy.tours = pieces;
  }
  greedy.walks.clear();
  for (const Path& tour : greedy.tours) greedy.walks.push_back(expandTour(tour, paths));
  return greedy;
}

}  // namespace

std::string algorithmName(PlannerAlgorithm algorithm) {
  for (const auto& entry : table()) {
    if (entry.second == algorithm) return entry.first;
  }
  throw std::invalid_argument("algorithmName: unknown algorithm");
}

bool parseAlgorithm(const std::string& name, PlannerAlgorithm* algorithm) {
  for (const auto& entry : table()) {
    if (name == entry.first) {
      *algorithm = entry.second;
      return true;
    }
  }
  return false;
}

std::vector<std::string> algorithmNames() {
  std::vector<std::string> names;
  for (const auto& entry : table()) names.push_back(entry.first);
  return names;
}

PlannerAlgorithm defaultAlgorithm(int vertex_count) {
  return vertex_count <= kMaxAllPairsVertices ? PlannerAlgorithm::kImproved : PlannerAlgorithm::kPartition;
}

CoveragePlanResult planCoverage(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                                PlannerAlgorithm algorithm, const PlannerOptions& options) {
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  CoveragePlanResult result;
  result.algorithm = algorithm;
  std::unique_ptr<ShortestPathSource> paths;
  Clock::time_point start = Clock::now();
  switch (algorithm) {
    case PlannerAlgorithm::kGreedyFloydWarshall:
      requireMatrixSize(graph, algorithm);
      paths.reset(new FloydWarshallPaths(graph));
      break;
    case PlannerAlgorithm::kGreedyFloydWarshallFast:
    case PlannerAlgorithm::kImproved:
      requireMatrixSize(graph, algorithm);
      paths.reset(new AllPairsPaths(graph));
      break;
    default:
      break;
  }
  result.distances_s = since(start);
  start = Clock::now();
  switch (algorithm) {
    case PlannerAlgorithm::kGreedyNearestNeighbour:
      result.plan = planGreedyNearestNeighbour(graph, starts);
      break;
    case PlannerAlgorithm::kGreedyAStar:
      result.plan = planGreedyAStar(graph, starts);
      break;
    case PlannerAlgorithm::kGreedyFloydWarshall:
      result.plan = planGreedyFloydWarshall(graph, starts, *paths);
      break;
    case PlannerAlgorithm::kGreedyFloydWarshallFast:
      result.plan = planGreedyFloydWarshallFast(graph, starts, *paths);
      break;
    case PlannerAlgorithm::kImproved:
      result.plan = planImproved(graph, starts, *paths, options, closedWalkLowerBound(graph, starts, *paths).value);
      break;
    case PlannerAlgorithm::kPartition: {
      PartitionOptions partition;
      partition.time_limit_s = options.time_limit_s;
      partition.seed = options.seed;
      result.plan = planPartitioned(graph, starts, partition);
      break;
    }
  }
  result.planner_s = since(start);
  start = Clock::now();
  if (!paths) {
    if (graph.vertexCount() <= kMaxAllPairsVertices && algorithm != PlannerAlgorithm::kPartition) {
      paths.reset(new AllPairsPaths(graph));
    } else {
      paths.reset(new OraclePaths(graph));
    }
  }
  result.lower_bound = closedWalkLowerBound(graph, starts, *paths);
  result.lower_bound_s = since(start);
  return result;
}

}  // namespace swarm_coverage
