#include "swarm_coverage/offline/coverage_planner.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <utility>

#include "swarm_coverage/core/deadline.h"
#include "swarm_coverage/offline/local_search.h"
#include "swarm_coverage/offline/partition_planner.h"
#include "swarm_coverage/offline/rectangle_tour.h"
#include "swarm_coverage/offline/shortest_path_source.h"
#include "swarm_coverage/offline/tour_annealing.h"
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

/// Kicks per vertex of the giant tour's search (a work cap, the same whatever the budget).
constexpr long kGiantTourKicksPerVertex = 2;

/// One closed tour from starts[0] through every vertex: one robot's greedy walk, reduced to first visits and
/// shortened by improveSingleTour (kGiantTourKicksPerVertex kicks per vertex; `deadline` only cuts it short).
Path giantTour(const NavigationGraph& graph, const std::vector<VertexId>& starts, const ShortestPathSource& paths,
               const PlannerOptions& options, const Deadline& deadline) {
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
    tour.time_limit_s = std::max(0.0, deadline.secondsLeft());
    tour.max_kicks = kGiantTourKicksPerVertex * static_cast<long>(giant.size());
    tour.seed = options.seed;
    improveSingleTour(&giant, *matrix, tour);
  }
  return giant;
}

/// Route first, cluster second (tour_split.h): the giant tour cut optimally into starts.size() tours, in
/// both directions, the better kept (empty when one tour cannot reach every vertex). A shared start takes
/// splitClosedTour, distinct starts splitCycleAtStarts.
std::vector<Path> splitGiantTour(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                                 const ShortestPathSource& paths, const PlannerOptions& options,
                                 const Deadline& deadline) {
  Path giant = giantTour(graph, starts, paths, options, deadline);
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

/// Re-solved transfers (local_search.h, transferFromLongest) after each search step with several robots, when the
/// longest tour has at most kMaxTransferTour entries (each trial re-solves a tour of about that size):
/// kTransferTrialsPerEntry re-solves per entry of the longest tour, each with kTransferKicksPerEntry kicks per entry.
constexpr std::size_t kMaxTransferTour = 600;
constexpr long kTransferTrialsPerEntry = 8;
constexpr long kTransferKicksPerEntry = 3;
/// After the transfers, chains of re-splits from the longest tour (local_search.h, resplitChainsFromLongest): at most
/// kChainDepth splits per chain, kChainTrialsPerEntry re-solves per entry of the longest tour, each re-solve a descent
/// only (3 kicks per entry made the chains of the first step about 16 times slower on passages_96 with 20 robots,
/// and gave the same plans on 11 instances at 5 fixed steps).
constexpr long kChainTrialsPerEntry = 8;
constexpr int kChainDepth = 3;
constexpr long kChainKicksPerEntry = 0;

/// Then simulated annealing of the division of cells (tour_annealing.h): kAnnealProposalsPerVertex x |V| proposals
/// in epoch 0, doubled each epoch up to kMaxAnnealShift times (session 7 at 5 s, one run each on the 32 instances
/// of issue 15 that `improved` plans: shorter on 19, never longer; passages_96 with 20 robots 244 -> 232).
constexpr long kAnnealProposalsPerVertex = 20;
constexpr int kMaxAnnealShift = 6;

/// Kicks per tour vertex of polishTours.
constexpr long kPolishKicksPerVertex = 5;
/// Anytime cycles of the cycled partition candidate (a step of its own; session 6 at 5 s, one run each: room-32-32-4
/// with 50 robots 24 -> 22, random-32-32-20 with 20 50 -> 48, never longer on 15 instances; 6 cycles gave no more).
constexpr int kPartitionCandidateCycles = 2;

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

/// True when every vertex of `graph` is reachable from one of `starts`.
bool everyVertexReachable(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                          const AllPairsPaths& paths) {
  for (VertexId v : graph.vertices()) {
    if (std::none_of(starts.begin(), starts.end(), [&](VertexId s) { return paths.distance(s, v) >= 0; })) {
      return false;
    }
  }
  return true;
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

/// The steps of planImproved's anytime sequence: the wall-clock budget is checked only here and as an abort
/// inside the steps, never to size a step's work.
class StepBudget {
 public:
  StepBudget(const Deadline& deadline, long max_steps) : deadline_(deadline), max_steps_(max_steps) {}
  /// True (and counted) when another step may start.
  bool startStep() {
    if (deadline_.passed() || (max_steps_ >= 0 && taken_ >= max_steps_)) return false;
    ++taken_;
    return true;
  }
  /// True once the budget has ended: the step running may have been cut short.
  bool cut() const { return deadline_.passed(); }
  const Deadline& deadline() const { return deadline_; }

 private:
  const Deadline deadline_;
  const long max_steps_;
  long taken_ = 0;
};

/// The anytime search of "improved", monotone in its budget by construction: every step's work is counted in
/// iterations (kicks, perturbation rounds, moves), never in seconds, and depends only on the seed and on the
/// steps before it, so a run with a larger budget goes through the same states first; only the outer sequence is
/// timed (StepBudget), and the best plan (leximax) over every state reached is kept. A step the budget cuts short
/// contributes its state only when that state lies on the uncut step's own path and the uncut step keeps its best
/// (the local searches do: their cut state is never better than what the uncut step returns); a cut construction
/// (giant tour, partition) is dropped. So a larger budget never returns a longer plan, whatever the load, and with
/// a step cap (PlannerOptions::max_steps) that the budget does not reach the plan depends only on the seed.
///
/// Candidates: for several robots a partition-first plan (the first phases of partition_planner.h with work-only
/// limits, then re-split; built whatever the budget and never cut, so that a plan is always returned); then, as
/// steps of their own, for distinct or shared starts the giant-tour split (route first, cluster second,
/// tour_split.h; its tour search kGiantTourKicksPerVertex kicks per vertex) and greedy-fw-fast (thesis §4.5, made
/// incremental), and for several robots the partition planner with kPartitionCandidateCycles of its anytime cycles
/// (ejection chains and boundary moves between regions, work-capped). With several robots and every vertex
/// reachable these come after the first search step (of the partition-first plan); otherwise the greedy is built
/// first, whatever the budget. Then epochs
/// e = 0, 1, ...: each candidate in turn, best first, is one step: for distinct starts re-split first (resplitTours:
/// concatenate its tours and cut the cycle optimally, which shifts work along the chain of neighbouring tours),
/// then polished tour by tour (polishTours) and searched by improveTours (seed = options.seed + 1009 e + c,
/// kFirstEpochRounds << e perturbation rounds), then, with several robots, given re-solved transfers from its longest
/// tour (transferFromLongest, work-capped; the deadline only stops it between trials) and chains of re-splits from it
/// (resplitChainsFromLongest, the same way) and simulated annealing of which tour covers which cell (annealTours,
/// kAnnealProposalsPerVertex x |V| << min(e, kMaxAnnealShift) proposals, the same way: it takes sideways and worse
/// moves where every leximax move first needs one). Ends when the budget or the step
/// cap ends, the longest tour meets `bound`, or after kStallEpochs epochs without a shorter plan once it is within
/// kNearBound of the bound or an epoch's rounds reach kSaturationRoundsPerVertex x |V|.
OfflinePlan planImproved(const NavigationGraph& graph, const std::vector<VertexId>& starts, const AllPairsPaths& paths,
                         const PlannerOptions& options, int bound) {
  StepBudget budget(Deadline::after(options.time_limit_s), options.max_steps);
  const Deadline& deadline = budget.deadline();
  // With several robots and every vertex reachable, the thesis greedy (the slowest construction with many robots,
  // and rarely the best start for spread ones) comes after the others; otherwise it is the plan.
  const bool reachable = starts.size() > 1 && everyVertexReachable(graph, starts, paths);
  OfflinePlan plan;
  plan.starts = starts;
  std::vector<std::vector<Path>> candidates;
  std::vector<long> best_key;
  auto consider = [&](const std::vector<Path>& tours) {
    std::vector<long> key = leximaxKey(tours, paths);
    if (best_key.empty() || key < best_key) {
      best_key = std::move(key);
      plan.tours = tours;
    }
  };
  auto addCandidate = [&](std::vector<Path> tours) {
    candidates.push_back(std::move(tours));
    consider(candidates.back());
  };
  auto greedyCandidate = [&] {
    OfflinePlan greedy = planGreedyFloydWarshallFast(graph, starts, paths);
    plan.status = greedy.status;
    plan.unvisited = greedy.unvisited;
    addCandidate(std::move(greedy.tours));
  };
  if (!reachable) greedyCandidate();
  const bool complete = plan.status == PlanStatus::kComplete;
  auto boundMet = [&] { return !best_key.empty() && best_key[0] <= bound; };
  const bool distinct = distinctStarts(starts);
  const bool connected = everyVertexReachable(graph, {starts[0]}, paths);  // one component holds every vertex
  // Re-splitting (tour_split.h) is cheap and deterministic: applied to each new candidate and before each search.
  auto resplit = [&](std::vector<Path>* tours) {
    if (!distinct || !connected) return;
    bool changed = false;
    std::vector<Path> pieces = resplitTours(*tours, starts, paths, &changed);
    if (changed) {
      *tours = std::move(pieces);
      consider(*tours);
    }
  };
  if (reachable) {
    // The first construction runs whatever the budget and is never cut (a plan is always returned, and the same
    // one), so it is a cheap one: the partition's first phases only, with work-only limits; the searches below
    // continue its tours.
    PartitionOptions partition;
    partition.time_limit_s = std::numeric_limits<double>::infinity();
    partition.work_only = true;
    partition.max_cycles = 0;
    partition.rebalance_by_length = false;
    partition.balance_iterations = 8;
    partition.seed = options.seed;
    partition.threads = 1;
    addCandidate(planPartitioned(graph, starts, partition).tours);
    resplit(&candidates.back());
  }
  // The other constructions, each a step of its own: with several robots they come after the first search of the
  // partition-first plan (under load that search gets the CPU first; the greedy is the slowest with many robots).
  auto constructOthers = [&] {
    if (complete && connected && (sharedStart(starts) || distinct) && !boundMet() && budget.startStep()) {
      std::vector<Path> pieces = splitGiantTour(graph, starts, paths, options, deadline);
      if (!pieces.empty() && !budget.cut()) addCandidate(std::move(pieces));  // a cut giant tour is dropped
    }
    if (reachable && !boundMet() && budget.startStep()) greedyCandidate();
    if (reachable && starts.size() > 1 && !boundMet() && budget.startStep()) {
      // The partition planner's own search (ejection chains, boundary moves by measured lengths) for a few cycles:
      // its regions move whole groups of cells between tours, which the moves of local_search.h do not.
      PartitionOptions partition;
      partition.time_limit_s = std::max(0.0, deadline.secondsLeft());
      partition.work_only = true;
      partition.max_cycles = kPartitionCandidateCycles;
      partition.seed = options.seed;
      partition.threads = 1;
      partition.lower_bound = bound;
      OfflinePlan cycled = planPartitioned(graph, starts, partition);
      if (!budget.cut()) {  // a cut one is dropped
        addCandidate(std::move(cycled.tours));
        resplit(&candidates.back());
      }
    }
  };
  if (!reachable) constructOthers();
  bool constructed = !reachable;
  const bool several = starts.size() > 1;
  int stalled = 0;
  bool stop = false;
  for (int epoch = 0; complete && !boundMet() && !stop; ++epoch) {
    const int rounds = kFirstEpochRounds << std::min(epoch, kMaxEpochShift);
    const std::vector<long> key_before = best_key;
    // The most promising candidate first (leximax order; stable, so ties keep their order).
    std::stable_sort(candidates.begin(), candidates.end(), [&](const std::vector<Path>& a, const std::vector<Path>& b) {
      return leximaxKey(a, paths) < leximaxKey(b, paths);
    });
    for (std::size_t c = 0; c < candidates.size() && !boundMet(); ++c) {
      if (!budget.startStep()) {
        stop = true;
        break;
      }
      resplit(&candidates[c]);
      LocalSearchOptions search;
      search.seed = options.seed + 1009u * static_cast<std::uint32_t>(epoch) + static_cast<std::uint32_t>(c);
      search.target_max = bound;
      search.max_rounds = rounds;
      polishTours(&candidates[c], paths, search.seed, deadline);
      if (!budget.cut()) {
        search.time_limit_s = std::max(0.0, deadline.secondsLeft());  // only cuts the search short
        improveTours(&candidates[c], paths, search);
      }
      if (several && !budget.cut()) {
        std::size_t longest = 0;
        for (const Path& tour : candidates[c]) longest = std::max(longest, tour.size());
        if (longest <= kMaxTransferTour) {
          transferFromLongest(&candidates[c], paths, kTransferTrialsPerEntry * static_cast<long>(longest), deadline,
                              kTransferKicksPerEntry);
          if (!deadline.passed()) {
            resplitChainsFromLongest(&candidates[c], paths, kChainTrialsPerEntry * static_cast<long>(longest), deadline,
                                     kChainKicksPerEntry, kChainDepth);
          }
        }
      }
      if (several && !budget.cut()) {
        TourAnnealingOptions anneal;
        anneal.max_proposals = (kAnnealProposalsPerVertex * static_cast<long>(graph.vertexCount()))
                               << std::min(epoch, kMaxAnnealShift);
        anneal.seed = search.seed;
        anneal.target = bound;
        annealTours(&candidates[c], paths, anneal, deadline);
      }
      consider(candidates[c]);  // on the uncut step's path, and that path keeps its best
      if (budget.cut()) {
        stop = true;
        break;
      }
      if (!constructed) {  // after the first search step; the new candidates are searched in this epoch too
        constructed = true;
        constructOthers();
      }
    }
    if (stop) break;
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
  bool bound_known = false;
  if (algorithm == PlannerAlgorithm::kPartition) {
    // The partition planner's stop rule compares with the real bound (its search goes on above 1.05 of it).
    start = Clock::now();
    paths.reset(new OraclePaths(graph));
    result.lower_bound = closedWalkLowerBound(graph, starts, *paths);
    result.lower_bound_s = since(start);
    bound_known = true;
  }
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
      partition.work_only = true;  // monotone in the budget (partition_planner.h)
      partition.lower_bound = result.lower_bound.value;
      partition.max_cycles = options.max_steps < 0
                                 ? -1
                                 : static_cast<int>(std::min<long>(options.max_steps, std::numeric_limits<int>::max()));
      result.plan = planPartitioned(graph, starts, partition);
      break;
    }
  }
  result.planner_s = since(start);
  if (bound_known) return result;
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
