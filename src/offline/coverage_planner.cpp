#include "swarm_coverage/offline/coverage_planner.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <stdexcept>
#include <utility>

#include "swarm_coverage/core/deadline.h"
#include "swarm_coverage/offline/local_search.h"
#include "swarm_coverage/offline/partition_planner.h"
#include "swarm_coverage/offline/rectangle_tour.h"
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

/// One closed tour from starts[0] through every vertex: one robot's greedy walk, reduced to first visits and
/// shortened by improveSingleTour (deterministic on small maps: a kick cap of 20 per vertex).
Path giantTour(const NavigationGraph& graph, const std::vector<VertexId>& starts, const ShortestPathSource& paths,
               const PlannerOptions& options, double budget_s) {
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
    tour.max_kicks = 20L * static_cast<long>(giant.size());
    tour.seed = options.seed;
    improveSingleTour(&giant, *matrix, tour);
  }
  return giant;
}

/// Route first, cluster second (tour_split.h): the giant tour cut optimally into starts.size() tours, in
/// both directions, the better kept (empty when one tour cannot reach every vertex). A shared start takes
/// splitClosedTour, distinct starts splitCycleAtStarts.
std::vector<Path> splitGiantTour(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                                 const ShortestPathSource& paths, const PlannerOptions& options, double budget_s) {
  Path giant = giantTour(graph, starts, paths, options, budget_s);
  if (static_cast<int>(giant.size()) - 1 != graph.vertexCount()) return {};  // starts in several components
  auto split = [&](const Path& cycle) {
    return sharedStart(starts) ? splitClosedTour(cycle, static_cast<int>(starts.size()), paths)
                               : splitCycleAtStarts(cycle, starts, paths);
  };
  std::vector<Path> best = split(giant);
  std::reverse(giant.begin(), giant.end());  // the other direction cuts at other places
  std::vector<Path> other = split(giant);
  if (leximaxKey(other, paths) < leximaxKey(best, paths)) best.swap(other);
  return best;
}

/// Kicks per tour vertex of polishTours.
constexpr long kPolishKicksPerVertex = 5;

/// Shortens each tour on its own with the candidate-list search of tour_search.h (fast on long tours, where the
/// all-pairs moves of local_search.h are slow), kPolishKicksPerVertex kicks per vertex, until `deadline`.
void polishTours(std::vector<Path>* tours, const ShortestPathSource& paths, std::uint32_t seed,
                 const Deadline& deadline) {
  const AllPairsPaths* matrix = dynamic_cast<const AllPairsPaths*>(&paths);
  if (matrix == nullptr) return;
  for (std::size_t i = 0; i < tours->size() && !deadline.passed(); ++i) {
    Path& tour = (*tours)[i];
    if (tour.size() < 4) continue;
    TourSearchOptions options;
    options.time_limit_s = deadline.secondsLeft();
    options.max_kicks = kPolishKicksPerVertex * static_cast<long>(tour.size());
    options.seed = seed + static_cast<std::uint32_t>(i);
    improveSingleTour(&tour, *matrix, options);
  }
}

/// True when there are several robots, all at different starts.
bool distinctStarts(const std::vector<VertexId>& starts) {
  std::vector<VertexId> sorted = starts;
  std::sort(sorted.begin(), sorted.end());
  return starts.size() > 1 && std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
}

/// Work of one search step on a candidate: perturbation rounds of epoch e are kFirstEpochRounds << e (at most
/// kMaxEpochShift doublings), so later epochs give the surviving candidates longer searches.
constexpr int kFirstEpochRounds = 8;
constexpr int kMaxEpochShift = 12;
/// After this many epochs, candidates whose longest tour is above kCandidateSlack x the best one are dropped.
constexpr int kPruneAfterEpochs = 2;
constexpr double kCandidateSlack = 1.1;
/// The search ends early after kStallEpochs epochs in a row without a shorter plan, once the plan is within
/// kNearBound of the bound or an epoch's rounds reached kSaturationRoundsPerVertex x |V| (a small map whose
/// bound is not reachable would otherwise always use the whole budget).
constexpr int kStallEpochs = 3;
constexpr double kNearBound = 1.05;
constexpr long kSaturationRoundsPerVertex = 20;
/// Budget of the partition-first candidate [s] (a constant, not a share of the budget, so that a larger budget
/// repeats the same first steps: see planImproved).
constexpr double kPartitionCandidateSeconds = 1.0;
/// Budget of the giant tour's search in the shared-start split [s].
constexpr double kSplitTourSeconds = 0.5;

/// The anytime search of "improved". Candidates: greedy-fw-fast; with several robots also partition-first (at most
/// kPartitionCandidateSeconds); with a shared start or distinct starts also the giant-tour split (route first, cluster
/// second; its tour search at most kSplitTourSeconds). Then epochs e = 0, 1, ...: each candidate in turn, best first,
/// is polished tour by tour (polishTours) and gets local search (improveTours, seed = options.seed + 1009 e + c, at
/// most kFirstEpochRounds << e rounds) continuing from its own best tours; the best plan (leximax) over all is kept.
/// Stops when the budget ends, the longest tour meets `bound` (it cannot get shorter), or after kStallEpochs epochs
/// without a shorter plan once it is within kNearBound of the bound or an epoch's rounds reach
/// kSaturationRoundsPerVertex x |V|. No step's work depends on the budget (the two time limits above are constants),
/// only where the sequence is cut, and each step keeps its best: a larger budget runs the same steps first and never
/// returns a longer plan, as long as the two time-limited steps get the same CPU (same machine and load); when the
/// search ends before the budget, the plan depends only on the seed and those two steps.
OfflinePlan planImproved(const NavigationGraph& graph, const std::vector<VertexId>& starts, const AllPairsPaths& paths,
                         const PlannerOptions& options, int bound) {
  const Deadline deadline = Deadline::after(options.time_limit_s);
  OfflinePlan plan = planGreedyFloydWarshallFast(graph, starts, paths);
  const bool complete = plan.status == PlanStatus::kComplete;
  std::vector<std::vector<Path>> candidates{plan.tours};
  std::vector<long> best_key = leximaxKey(plan.tours, paths);
  auto consider = [&](const std::vector<Path>& tours) {
    std::vector<long> key = leximaxKey(tours, paths);
    if (key < best_key) {
      best_key = std::move(key);
      plan.tours = tours;
    }
  };
  auto boundMet = [&] { return !best_key.empty() && best_key[0] <= bound; };
  if (complete && starts.size() > 1 && !boundMet() && !deadline.passed()) {
    PartitionOptions partition;
    partition.time_limit_s = std::min(kPartitionCandidateSeconds, deadline.secondsLeft());
    partition.balance_iterations = 8;
    partition.seed = options.seed;
    candidates.push_back(planPartitioned(graph, starts, partition).tours);
    consider(candidates.back());
  }
  if (complete && (sharedStart(starts) || distinctStarts(starts)) && !boundMet() && !deadline.passed()) {
    std::vector<Path> pieces =
        splitGiantTour(graph, starts, paths, options, std::min(kSplitTourSeconds, deadline.secondsLeft()));
    if (!pieces.empty()) {
      candidates.push_back(std::move(pieces));
      consider(candidates.back());
    }
  }
  int stalled = 0;
  for (int epoch = 0; complete && !boundMet() && !deadline.passed(); ++epoch) {
    const int rounds = kFirstEpochRounds << std::min(epoch, kMaxEpochShift);
    const std::vector<long> key_before = best_key;
    // The most promising candidate first (leximax order; stable, so ties keep their order).
    std::stable_sort(candidates.begin(), candidates.end(), [&](const std::vector<Path>& a, const std::vector<Path>& b) {
      return leximaxKey(a, paths) < leximaxKey(b, paths);
    });
    for (std::size_t c = 0; c < candidates.size() && !boundMet() && !deadline.passed(); ++c) {
      LocalSearchOptions search;
      search.seed = options.seed + 1009u * static_cast<std::uint32_t>(epoch) + static_cast<std::uint32_t>(c);
      search.target_max = bound;
      search.max_rounds = rounds;
      search.time_limit_s = deadline.secondsLeft();
      polishTours(&candidates[c], paths, search.seed, deadline);
      improveTours(&candidates[c], paths, search);
      consider(candidates[c]);
    }
    if (epoch + 1 == kPruneAfterEpochs && candidates.size() > 1) {
      std::vector<std::vector<Path>> kept;
      for (std::vector<Path>& tours : candidates) {
        if (leximaxKey(tours, paths)[0] <= kCandidateSlack * best_key[0]) kept.push_back(std::move(tours));
      }
      candidates.swap(kept);
    }
    stalled = best_key < key_before ? 0 : stalled + 1;
    const bool near = best_key[0] <= kNearBound * bound;
    const bool saturated = rounds >= kSaturationRoundsPerVertex * graph.vertexCount();
    if (stalled >= kStallEpochs && (near || saturated)) break;
  }
  plan.walks.clear();
  for (const Path& tour : plan.tours) plan.walks.push_back(expandTour(tour, paths));
  return plan;
}

/// The easy case: one robot on an obstacle-free rectangle gets its optimal walk directly (rectangle_tour.h).
bool planEasyMap(const NavigationGraph& graph, const std::vector<VertexId>& starts, OfflinePlan* plan) {
  Path walk;
  if (starts.size() != 1 || !rectangleCoverageWalk(graph, starts[0], &walk)) return false;
  plan->status = PlanStatus::kComplete;
  plan->starts = starts;
  plan->tours = {walk};
  plan->walks = {walk};
  std::vector<char> seen(graph.cellCount(), 0);
  int visited = 0;
  for (VertexId v : walk) visited += seen[v]++ == 0 ? 1 : 0;
  plan->unvisited = graph.vertexCount() - visited;
  if (plan->unvisited != 0) plan->status = PlanStatus::kStuck;  // other components
  return true;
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
  checkStarts(graph, starts, "planCoverage");
  CoveragePlanResult result;
  result.algorithm = algorithm;
  std::unique_ptr<ShortestPathSource> paths;
  Clock::time_point start = Clock::now();
  // The improving planners answer an obstacle-free rectangle at once (the walk meets the bound).
  const bool improving = algorithm == PlannerAlgorithm::kPartition ||
                         (algorithm == PlannerAlgorithm::kImproved && graph.vertexCount() <= kMaxAllPairsVertices);
  if (improving && planEasyMap(graph, starts, &result.plan)) {
    result.planner_s = since(start);
    start = Clock::now();
    result.lower_bound = closedWalkLowerBound(graph, starts);
    result.lower_bound_s = since(start);
    return result;
  }
  start = Clock::now();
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
      result.plan = planImproved(graph, starts, static_cast<const AllPairsPaths&>(*paths), options,
                                 closedWalkLowerBound(graph, starts, *paths).value);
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
