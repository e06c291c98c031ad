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

/// Greedy + local search; with several robots also partition-first + local search, keeping the better.
/// Stops searching once the longest tour meets `bound` (it cannot get shorter).
OfflinePlan planImproved(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                         const ShortestPathSource& paths, const PlannerOptions& options, int bound) {
  OfflinePlan greedy = planGreedyFloydWarshallFast(graph, starts, paths);
  LocalSearchOptions search;
  search.seed = options.seed;
  search.target_max = bound;
  search.max_rounds = 100 + 10 * graph.vertexCount();  // small maps finish well before the budget
  search.time_limit_s = starts.size() > 1 ? 0.4 * options.time_limit_s : options.time_limit_s;
  improveTours(&greedy.tours, paths, search);
  if (starts.size() > 1 && greedy.status == PlanStatus::kComplete && leximaxKey(greedy.tours, paths)[0] > bound) {
    PartitionOptions partition;
    partition.time_limit_s = 0.2 * options.time_limit_s;
    partition.balance_iterations = 8;
    partition.seed = options.seed;
    OfflinePlan regions = planPartitioned(graph, starts, partition);
    improveTours(&regions.tours, paths, search);
    if (leximaxKey(regions.tours, paths) < leximaxKey(greedy.tours, paths)) greedy.tours = regions.tours;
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
