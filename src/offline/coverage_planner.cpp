#include "swarm_coverage/offline/coverage_planner.h"

#include <chrono>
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
    case PlannerAlgorithm::kImproved: {
      result.plan = planGreedyFloydWarshallFast(graph, starts, *paths);
      LocalSearchOptions search;
      search.time_limit_s = options.time_limit_s;
      search.seed = options.seed;
      search.max_rounds = 100 + 10 * graph.vertexCount();  // small maps finish well before the budget
      improveTours(&result.plan.tours, *paths, search);
      result.plan.walks.clear();
      for (const Path& tour : result.plan.tours) result.plan.walks.push_back(expandTour(tour, *paths));
      break;
    }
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
