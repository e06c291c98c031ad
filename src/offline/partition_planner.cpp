#include "swarm_coverage/offline/partition_planner.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <utility>

#include "swarm_coverage/core/bfs_distances.h"
#include "swarm_coverage/core/deadline.h"
#include "swarm_coverage/core/floyd_warshall.h"
#include "swarm_coverage/offline/shortest_path_source.h"
#include "swarm_coverage/offline/tour_search.h"
#include "swarm_coverage/offline/walk_splice.h"

namespace swarm_coverage {
namespace {

/// Regions up to this factor above the mean size are left as grown (cell moves make ragged regions).
constexpr double kRebalanceTolerance = 1.03;
/// How far below the most loaded other region a region may go in one batch of boundary moves [share of the
/// mean load].
constexpr double kBatchSlack = 0.01;
/// Kicks per region vertex of one continuation of the longest tour.
constexpr long kSliceKicksPerVertex = 4;
/// Continuations in a row that may leave their tour as long as it was before the longest tour is left for
/// another partition.
constexpr int kMaxStalledSlices = 4;
/// Cycles (continuations until stalled, ejection chains, one partition by measured lengths) in a row without a
/// shorter longest tour after which the search stops once within kNearBound of the bound. Above it the search
/// goes on until the budget ends (or the cycle cap), escalating; only a run with neither a budget nor a cycle cap
/// stops after kMaxIdleCycles such cycles, so that it ends. Counts, not times: a small map's plan depends only on
/// the seed.
constexpr int kMaxFruitlessCycles = 3;
constexpr int kMaxIdleCycles = 12;
constexpr double kNearBound = 1.05;
/// Escalation levels of the fruitless cycles: level e continues with kSliceKicksPerVertex x 2^e kicks per vertex
/// and tries more ejection chains; after the last level it starts again at 0 (with new seeds).
constexpr int kMaxEscalation = 3;
/// Ejection chains: regions on the path from a source to a target in the region adjacency graph [hops, at most].
constexpr int kMaxChainHops = 6;
/// Targets tried per source and sources per round, at escalation level e: kChainTargets + e and kChainSources + e.
constexpr int kChainTargets = 2;
constexpr int kChainSources = 3;
/// Kicks per region vertex of a re-solved tour of a chain.
constexpr long kChainKicksPerVertex = 3;
/// Attempts (re-solved chains) of one round of chains per robot, at most.
constexpr int kChainAttemptsPerRobot = 4;
/// The phase limits below are shares of min(budget, this) [s], so that a larger budget than this repeats the
/// same first phases and only adds later ones (never a longer plan, on the same machine).
constexpr double kReferenceBudgetSeconds = 5.0;
/// Rounds of rebalancing by measured tour lengths, each expected (by the last round's duration) to end before
/// this share of the budget.
constexpr int kRebalanceRounds = 3;
constexpr double kRebalanceBudgetShare = 0.95;
/// Longest a round of boundary moves may take [share of the budget] (on maps with many sealed regions the
/// moves by measured lengths can go on for thousands of one-cell batches).
constexpr double kMovesBudgetShare = 0.15;
/// A round of boundary moves by measured lengths moves at most |V| / this many cells (a cap that, unlike the
/// time limit, does not depend on the machine's speed).
constexpr long kLengthMovesDivisor = 10;
/// Halvings of that cap after dropped rounds in a row before it starts again at |V| / kLengthMovesDivisor.
constexpr int kMaxMoveHalvings = 6;
/// A region's tour may pass through up to this many layers of cells around it (regionWithMargin) ...
constexpr int kMarginLayers = 16;
/// ... and through at most min(|R|, this) of them: a larger matrix makes every later re-plan slower, and at 600
/// the 5 s runs on the 256x256 city maps with 20 robots got fewer re-plans done and came out longer.
constexpr std::size_t kMarginCells = 300;
/// Region matrices kept for continuing tours (up to 32 MB each, kMaxRegionMatrixVertices^2 16-bit entries).
constexpr std::size_t kCachedMatrices = 3;

/// One region's closed tour on the subgraph induced by the region and its margin (regionWithMargin).
struct RegionTour {
  Path tour;
  Path walk;
  long length = 0;
  std::vector<Path> piece_tours;  ///< a split region: the tour of each piece (to continue from)
};

/// How much search planRegion spends on one region.
struct RegionSearch {
  double seconds = 0.0;        ///< wall-clock budget of the kicks [s]
  long kicks_per_vertex = -1;  ///< cap on kicks per region vertex (-1: the budget only)
  std::uint32_t seed = 1;      ///< seed of the kicks
  bool share_seconds = true;   ///< a split region's pieces get equal shares of `seconds` (else each all of it,
                               ///< so that only the overall deadline cuts a piece: PartitionOptions::work_only)
};

/// The lower bound of one robot's closed walk over `cells` vertices of a bipartite grid graph: every vertex
/// once, rounded up to even (closed walks on a 4-connected grid have even length).
long singleRobotBound(std::size_t cells) { return cells <= 1 ? 0 : static_cast<long>(cells + cells % 2); }

NavigationGraph inducedGraph(const NavigationGraph& graph, const std::vector<VertexId>& region) {
  GridMap map(graph.map().width(), graph.map().height(), true);
  map.setCellSize(graph.map().cellSize());
  for (VertexId v : region) map.setBlocked(v, false);
  return NavigationGraph(map);
}

/// A region's subgraph (the region and its margin, regionWithMargin) with its all-pairs matrix (AllPairsPaths
/// keeps a reference: never moved), and which of its cells are the region's own.
struct RegionMatrix {
  RegionMatrix(const NavigationGraph& graph, const std::vector<VertexId>& region)
      : sub(inducedGraph(graph, regionWithMargin(graph, region, kMarginLayers, kMarginCells))),
        paths(sub),
        own(graph.cellCount(), 0) {
    for (VertexId v : region) own[v] = 1;
  }
  NavigationGraph sub;
  AllPairsPaths paths;
  std::vector<char> own;  ///< per cell id: 1 for the region's cells
};

/// The matrices of the most recently planned regions (by region index), so that continuing a tour in a later
/// slice does not rebuild its matrix; older ones are dropped to bound the memory.
class RegionMatrixCache {
 public:
  explicit RegionMatrixCache(std::size_t capacity) : capacity_(capacity) {}

  const RegionMatrix& get(int key, const NavigationGraph& graph, const std::vector<VertexId>& region) {
    for (std::size_t k = 0; k < entries_.size(); ++k) {
      if (entries_[k].first == key) {
        std::rotate(entries_.begin() + k, entries_.begin() + k + 1, entries_.end());  // most recent last
        return *entries_.back().second;
      }
    }
    put(key, std::unique_ptr<RegionMatrix>(new RegionMatrix(graph, region)));
    return *entries_.back().second;
  }

  /// Keeps a matrix built elsewhere under `key` (most recent).
  void put(int key, std::unique_ptr<RegionMatrix> matrix) {
    if (entries_.size() >= capacity_ && !entries_.empty()) entries_.erase(entries_.begin());
    entries_.emplace_back(key, std::move(matrix));
  }

 private:
  std::size_t capacity_;
  std::vector<std::pair<int, std::unique_ptr<RegionMatrix>>> entries_;
};

/// Preorder of a depth-first search from `start` (neighbours in increasing id order), closed at the start: the
/// first tour of a region (shorter than 2 |R|, as each step back up the search tree becomes a shortcut).
/// Only cells with own[v] != 0 are entered (the region within its margin).
Path depthFirstTour(const NavigationGraph& graph, VertexId start, const std::vector<char>& own) {
  std::vector<char> seen(graph.cellCount(), 0);
  std::vector<std::pair<VertexId, int>> stack{{start, 0}};
  Path tour{start};
  seen[start] = 1;
  while (!stack.empty()) {
    std::pair<VertexId, int>& top = stack.back();
    const VertexRange next = graph.neighbours(top.first);
    if (top.second >= next.size()) {
      stack.pop_back();
      continue;
    }
    const VertexId w = next[top.second++];
    if (seen[w] || !own[w]) continue;
    seen[w] = 1;
    tour.push_back(w);
    stack.emplace_back(w, 0);
  }
  tour.push_back(start);
  return tour;
}

/// Plans (previous == nullptr: from depthFirstTour) or continues (from previous's tour) the closed tour of one
/// region from `start` with improveSingleTour on the region's own matrix (from `cache` under `key` when given).
RegionTour planRegion(const NavigationGraph& graph, const std::vector<VertexId>& region, VertexId start,
                      const RegionSearch& search, const RegionTour* previous, RegionMatrixCache* cache = nullptr,
                      int key = -1) {
  if (static_cast<int>(region.size()) > kMaxRegionMatrixVertices) {
    // Too large for one matrix: split into sub-regions seeded at the start and at farthest points, plan their
    // closed tours, and splice them into the start's one where they run side by side (walk_splice.h).
    const NavigationGraph sub = inducedGraph(graph, region);
    const int parts = (sub.vertexCount() + kMaxRegionMatrixVertices - 1) / kMaxRegionMatrixVertices + 1;
    const std::vector<VertexId> seeds = farthestPointStarts(sub, parts, start);  // seeds[0] == start
    const std::vector<std::vector<VertexId>> pieces = growBalancedRegions(sub, seeds, std::vector<double>(parts, 1.0));
    RegionTour result;
    std::vector<Path> piece_walks;
    for (int j = 0; j < parts; ++j) {
      RegionSearch piece_search = search;
      if (search.share_seconds) piece_search.seconds = search.seconds / parts;
      piece_search.seed = search.seed + static_cast<std::uint32_t>(j);
      RegionTour piece_previous;
      const bool has_previous = previous != nullptr && static_cast<int>(previous->piece_tours.size()) == parts;
      if (has_previous) piece_previous.tour = previous->piece_tours[j];
      RegionTour piece = planRegion(sub, pieces[j], seeds[j], piece_search, has_previous ? &piece_previous : nullptr);
      result.piece_tours.push_back(std::move(piece.tour));
      piece_walks.push_back(std::move(piece.walk));
    }
    result.walk = piece_walks[0];
    // The pieces partition the connected region and each walk covers its piece, so every piece not yet joined
    // has a cell beside a joined one: the join cannot fail.
    if (joinClosedWalks(sub, std::vector<Path>(piece_walks.begin() + 1, piece_walks.end()), &result.walk) < 0) {
      throw std::logic_error("planPartitioned: the pieces of a split region do not touch");
    }
    result.tour = result.walk;
    result.length = pathLength(result.walk);
    return result;
  }
  std::unique_ptr<RegionMatrix> own;
  const RegionMatrix* matrix = nullptr;
  if (cache != nullptr) {
    matrix = &cache->get(key, graph, region);
  } else {
    own.reset(new RegionMatrix(graph, region));
    matrix = own.get();
  }
  RegionTour result;
  result.tour = previous != nullptr ? previous->tour : depthFirstTour(matrix->sub, start, matrix->own);
  TourSearchOptions options;
  options.time_limit_s = search.seconds;
  options.max_kicks = search.kicks_per_vertex < 0 ? -1 : search.kicks_per_vertex * static_cast<long>(region.size());
  options.seed = search.seed;
  improveSingleTour(&result.tour, matrix->paths, options);
  result.walk = expandTour(result.tour, matrix->paths);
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
/// and both regions stay connected (isSimplePoint); starts never move; stops at `deadline` at the latest. Fixes what
/// growth cannot: a region sealed in by its neighbours early.
void rebalanceRegions(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                      const std::vector<double>& ratio, double tolerance, std::vector<std::vector<VertexId>>* regions,
                      long max_moves, const Deadline& deadline) {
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
  for (long move = 0; move < max_moves && !deadline.passed(); ++move) {
    int a = -1;
    for (int i = 0; i < robots; ++i) {
      if (!stuck[i] && (a < 0 || load(i) > load(a))) a = i;
    }
    if (a < 0 || load(a) <= tolerance * mean) break;  // cell moves make ragged regions: only fix outliers
    auto inside_a = [&](VertexId u) { return owner[u] == a || u == starts[a]; };
    // One scan of a's cells collects the candidate moves, least loaded receiver first; they are applied in
    // that order (each re-checked against the regions as they are by then) while a stays about the most loaded
    // (within kBatchSlack of the mean: one scan per cell would cost O(|R|) per move).
    std::vector<std::pair<double, VertexId>> candidates;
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
      if (b >= 0 && load(b) + ratio[b] < load(a)) candidates.emplace_back(load(b), v);
    }
    members[a] = std::move(kept);
    std::stable_sort(
        candidates.begin(), candidates.end(),
        [](const std::pair<double, VertexId>& x, const std::pair<double, VertexId>& y) { return x.first < y.first; });
    double other_max = 0.0;
    for (int i = 0; i < robots; ++i) {
      if (i != a && !stuck[i]) other_max = std::max(other_max, load(i));
    }
    long applied = 0;
    for (const auto& candidate : candidates) {
      if (move + applied >= max_moves || load(a) <= tolerance * mean) break;
      if (applied > 0 && load(a) + kBatchSlack * mean < other_max) break;
      const VertexId v = candidate.second;
      if (owner[v] != a) continue;
      int b = -1;
      for (VertexId w : graph.neighbours(v)) {
        const int o = owner[w];
        if (o >= 0 && o != a && (b < 0 || load(o) < load(b))) b = o;
      }
      if (b < 0 || load(b) + ratio[b] >= load(a) || !isSimplePoint(map, v, inside_a)) continue;
      owner[v] = b;
      --size[a];
      ++size[b];
      members[b].push_back(v);
      other_max = std::max(other_max, load(b));
      stuck[b] = 0;  // its shape changed
      ++applied;
    }
    if (applied == 0) {
      stuck[a] = 1;  // nothing can leave the most loaded region; try the next one
      continue;
    }
    move += applied - 1;
    // a got lighter: only its neighbours may now have a move into it (re-scanning every stuck region after
    // each batch made this quadratic on maps with many sealed regions).
    for (VertexId v : members[a]) {
      if (owner[v] != a) continue;
      for (VertexId w : graph.neighbours(v)) {
        if (owner[w] >= 0) stuck[owner[w]] = 0;
      }
    }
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

/// Part (a) of closedWalkLowerBound (lower_bound.h): even ceil((|V| - k) / N) + 1 over the vertices reachable
/// from the starts.
int countingBound(const NavigationGraph& graph, const std::vector<VertexId>& starts) {
  std::vector<VertexId> distinct = starts;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  const std::vector<bool> reachable = graph.reachableFrom(distinct);
  long others = -static_cast<long>(distinct.size());
  for (VertexId v : graph.vertices()) others += reachable[v] ? 1 : 0;
  if (others <= 0) return 0;
  const long robots = static_cast<long>(starts.size());
  long bound = (others + robots - 1) / robots + 1;
  return static_cast<int>(bound + bound % 2);
}

/// Runs body(k) for k = 0 .. count-1 on up to `threads` threads (the calling one included), each taking the
/// next k in turn; an exception thrown by a body is rethrown here once all threads have joined.
void parallelFor(int count, int threads, const std::function<void(int, int)>& body) {
  const int workers = std::max(1, std::min(threads, count));
  std::atomic<int> next(0);
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(workers));
  auto work = [&](int worker) {
    try {
      for (int k = next++; k < count; k = next++) body(k, workers);
    } catch (...) {
      errors[static_cast<std::size_t>(worker)] = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  for (int worker = 1; worker < workers; ++worker) pool.emplace_back(work, worker);
  work(0);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }
}

/// The phases of planPartitioned (see partition_planner.h), sharing the regions, their tours and the budget.
class PartitionSearch {
 public:
  PartitionSearch(const NavigationGraph& graph, const std::vector<VertexId>& starts, const PartitionOptions& options)
      : graph_(graph),
        starts_(starts),
        options_(options),
        robots_(static_cast<int>(starts.size())),
        deadline_(Deadline::after(options.time_limit_s)),
        reference_s_(std::min(options.time_limit_s, kReferenceBudgetSeconds)),
        threads_(options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency())),
        matrices_(kCachedMatrices),
        keys_(starts.size()),
        is_start_(graph.cellCount(), 0),
        bound_(options.lower_bound > 0 ? options.lower_bound : countingBound(graph, starts)) {
    std::iota(keys_.begin(), keys_.end(), 0);
    for (VertexId s : starts) is_start_[s] = 1;
  }

  OfflinePlan run() {
    growEvenRegions();
    // Growth cannot shrink a region that sealed others in: move boundary cells towards the smaller neighbours.
    rebalanceRegions(graph_, starts_, std::vector<double>(robots_, 1.0), kRebalanceTolerance, &regions_,
                     graph_.vertexCount(), options_.work_only ? Deadline::never() : phaseDeadline());
    std::vector<int> everyone(static_cast<std::size_t>(robots_));
    std::iota(everyone.begin(), everyone.end(), 0);
    const Stopwatch first_tours;
    tours_.assign(static_cast<std::size_t>(robots_), RegionTour());
    planFirstTours(regions_, everyone, &tours_, /*uncut=*/options_.work_only);
    double round_s = first_tours.seconds();
    for (int round = 1; options_.rebalance_by_length && round <= kRebalanceRounds; ++round) {
      if (!options_.work_only && elapsed_.seconds() + round_s > kRebalanceBudgetShare * reference_s_) break;
      const Stopwatch this_round;
      const bool kept = rebalanceByLength(round);
      round_s = this_round.seconds();
      if (!kept) break;
    }
    first_longest_ = longest();
    // Anytime: continue the longest tour until it stalls, then ejection chains from the longest tours, then
    // another partition by the measured lengths; until the budget ends, the plan meets the bound (one robot: its
    // tour its region's bound), or kMaxFruitlessCycles cycles in a row changed nothing while the plan is within
    // kNearBound of the bound. Above that, a fruitless cycle escalates the next one (more kicks, more chains; other
    // seeds each cycle). Each step only keeps what is shorter.
    int fruitless = 0;
    int level = 0;
    const bool unbounded =
        options_.max_cycles < 0 && deadline_.secondsLeft() == std::numeric_limits<double>::infinity();
    int cycles = 0;  // started, so completed: a cut step ends early but its cycle still counts
    for (int cycle = 0; !deadline_.passed() && (options_.max_cycles < 0 || cycle < options_.max_cycles); ++cycle) {
      cycles = cycle + 1;
      const long before = longest();
      // A longest tour at its region's bound cannot get shorter by kicks, but its region can by chains (with one
      // robot nothing else is left to try).
      const bool at_bound = continueLongest(level);
      if (at_bound && robots_ == 1) break;
      if (!deadline_.passed()) chainsFromLongest(level, cycle);
      if (options_.rebalance_by_length && !deadline_.passed()) rebalanceByLength(kRebalanceRounds + 1 + cycle);
      fruitless = longest() < before ? 0 : fruitless + 1;
      level = fruitless == 0 ? 0 : (level + 1) % (kMaxEscalation + 1);
      if (longest() <= bound_) break;
      const bool near = longest() <= kNearBound * bound_;
      if ((near && fruitless >= kMaxFruitlessCycles) || (unbounded && fruitless >= kMaxIdleCycles)) break;
    }
    if (options_.stats != nullptr) {
      options_.stats->cycles = cycles;
      options_.stats->bound = bound_;
      options_.stats->first_longest = first_longest_;
      options_.stats->chains_tried = chains_tried_;
      options_.stats->chains_kept = chains_kept_;
    }
    return assemble();
  }

 private:
  /// Regrows with weights corrected towards the mean size and keeps the most even partition (its weights are
  /// the next round's start, so stuck regions cannot drive the weights away).
  void growEvenRegions() {
    std::vector<double> weights(robots_, 1.0);
    std::vector<double> best_weights = weights;
    long best_largest = -1;
    for (int round = 0; round < std::max(1, options_.balance_iterations); ++round) {
      std::vector<std::vector<VertexId>> regions = growBalancedRegions(graph_, starts_, weights);
      long largest = 0;
      long total = 0;
      for (const std::vector<VertexId>& region : regions) {
        largest = std::max<long>(largest, static_cast<long>(region.size()));
        total += static_cast<long>(region.size());
      }
      if (best_largest < 0 || largest < best_largest) {
        best_largest = largest;
        regions_ = std::move(regions);
        best_weights = weights;
      } else {
        weights = best_weights;
      }
      const double mean = static_cast<double>(total) / robots_;
      for (int i = 0; i < robots_; ++i) {
        const double size = static_cast<double>(regions_[i].size());
        weights[i] *= std::max(0.5, std::min(2.0, std::pow(mean / size, 0.7)));
      }
    }
  }

  /// First tours of the regions listed in `which`: depth-first tour, descent and options_.kicks_per_vertex
  /// kicks per vertex (so that the result does not depend on the machine's speed unless the budget runs out
  /// first: each region gets an equal share of what is left), `threads_` regions at a time (each with its own
  /// matrix; the cache is not shared).
  /// With `uncut`, the budget does not apply (work_only's first construction, see run()).
  void planFirstTours(const std::vector<std::vector<VertexId>>& regions, const std::vector<int>& which,
                      std::vector<RegionTour>* tours, bool uncut = false) {
    const int count = static_cast<int>(which.size());
    parallelFor(count, threads_, [&](int k, int workers) {
      const int i = which[k];
      if (!uncut && options_.work_only && deadline_.passed()) return;  // the step is dropped anyway
      const double left = std::max(0.0, deadline_.secondsLeft());
      RegionSearch search;
      search.seconds = options_.work_only ? left : std::min(left, left * workers / static_cast<double>(count - k));
      if (uncut) search.seconds = std::numeric_limits<double>::infinity();
      search.share_seconds = !options_.work_only;
      search.kicks_per_vertex = options_.kicks_per_vertex;
      search.seed = options_.seed + static_cast<std::uint32_t>(i);
      (*tours)[i] = planRegion(graph_, regions[i], starts_[i], search, nullptr);
    });
  }

  /// One round of boundary moves with each region's load = its tour's length per cell x its cells (dead ends
  /// and ragged borders cost extra moves), new tours for the regions that changed (in the anytime cycles re-solved
  /// from their old tours where one matrix holds them); the new partition is kept (true) only if its longest tour
  /// is shorter.
  bool rebalanceByLength(int round) {
    std::vector<double> ratio(robots_, 1.0);
    for (int i = 0; i < robots_; ++i) {
      if (regions_[i].size() > 1) ratio[i] = std::max(1.0, static_cast<double>(tours_[i].length) / regions_[i].size());
    }
    std::vector<std::vector<VertexId>> regions = regions_;
    // A dropped round is not repeated as it was: the next one may move half as many cells (fewer regions change,
    // so fewer fresh first tours can come out longer), down to kMaxMoveHalvings halvings, then all again.
    const long max_moves = std::max<long>(1, (graph_.vertexCount() / kLengthMovesDivisor) >> move_halvings_);
    rebalanceRegions(graph_, starts_, ratio, kRebalanceTolerance, &regions, max_moves, phaseDeadline());
    if (options_.work_only && deadline_.passed()) return false;  // cut short: dropped (see below)
    std::vector<int> changed;
    for (int i = 0; i < robots_; ++i) {
      if (regions[i] != regions_[i]) changed.push_back(i);
    }
    if (changed.empty()) return false;
    std::vector<RegionTour> tours = tours_;
    // In the anytime cycles, regions small enough for one matrix, before and after, continue from their old tours
    // (as after a chain); the others, and every region in the first rounds, get new first tours.
    std::vector<int> fresh;
    std::vector<int> warm;
    for (int i : changed) {
      const bool small = round > kRebalanceRounds && static_cast<int>(regions[i].size()) <= kMaxRegionMatrixVertices &&
                         static_cast<int>(regions_[i].size()) <= kMaxRegionMatrixVertices;
      (small ? warm : fresh).push_back(i);
    }
    planFirstTours(regions, fresh, &tours);
    parallelFor(static_cast<int>(warm.size()), threads_, [&](int k, int) {
      const int i = warm[k];
      if (options_.work_only && deadline_.passed()) return;
      const RegionMatrix matrix(graph_, regions[i]);
      tours[i] = resolvedTour(matrix, tours_[i].tour, starts_[i],
                              options_.seed + static_cast<std::uint32_t>(i) + 7u * static_cast<std::uint32_t>(round));
    });
    // A step the budget cut short (work_only) is dropped: its regions and tours are not the uncut step's.
    if (options_.work_only && deadline_.passed()) return false;
    if (longestOf(tours) >= longest()) {
      move_halvings_ = (move_halvings_ + 1) % (kMaxMoveHalvings + 1);
      return false;
    }
    move_halvings_ = 0;
    regions_ = std::move(regions);
    tours_ = std::move(tours);
    for (int i : changed) keys_[i] = robots_ * round + i;
    return true;
  }

  /// Slices of kSliceKicksPerVertex x 2^level kicks per vertex on whichever tour is longest (the min-max
  /// objective), continuing from it, until kMaxStalledSlices slices in a row did not shorten their tour or the
  /// budget ends; true when the longest tour meets its region's bound (|R_i| rounded up to even).
  bool continueLongest(int level) {
    for (int stalled = 0; stalled < kMaxStalledSlices && !deadline_.passed();) {
      int i = 0;
      for (int r = 1; r < robots_; ++r) {
        if (tours_[r].length > tours_[i].length) i = r;
      }
      if (tours_[i].length <= singleRobotBound(regions_[i].size())) return true;
      RegionSearch search;
      search.seconds = deadline_.secondsLeft();
      search.kicks_per_vertex = kSliceKicksPerVertex << level;
      search.share_seconds = !options_.work_only;
      search.seed = options_.seed + static_cast<std::uint32_t>(i) + 7919u * ++slices_;
      RegionTour improved = planRegion(graph_, regions_[i], starts_[i], search, &tours_[i], &matrices_, keys_[i]);
      stalled = improved.length < tours_[i].length ? 0 : stalled + 1;
      if (improved.length <= tours_[i].length) tours_[i] = std::move(improved);
    }
    return false;
  }

  /// Rounds of ejection chains (partition_planner.h): from the longest tours (up to kChainSources + level of them,
  /// longest first) cells pass along a path of neighbouring regions to a shorter one; the regions on the path get
  /// re-solved tours (their old tours with the cells that left dropped and those that came inserted, then
  /// kChainKicksPerVertex kicks per vertex) and the chain is kept when the sorted lengths get leximax-shorter.
  /// After a kept chain the round starts again from the new longest tour; at most kChainAttemptsPerRobot x N
  /// attempts; a chain whose cells cannot be moved breadth-first is tried again with simple points (tryChain).
  /// Regions above kMaxRegionMatrixVertices take no part. A chain the budget cut short is dropped.
  void chainsFromLongest(int level, int cycle) {
    const int attempts_cap = kChainAttemptsPerRobot * robots_;
    int attempts = 0;
    bool kept = true;
    while (kept && attempts < attempts_cap && !deadline_.passed()) {
      kept = false;
      std::vector<int> order(static_cast<std::size_t>(robots_));
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return tours_[a].length > tours_[b].length; });
      const RegionGraph regions = regionGraph();
      for (int k = 0; k < std::min(kChainSources + level, robots_) && !kept && attempts < attempts_cap; ++k) {
        const int source = order[k];
        if (static_cast<int>(regions_[source].size()) > kMaxRegionMatrixVertices) continue;
        for (const std::vector<int>& path : chainPaths(regions, source, kChainTargets + level)) {
          const long gap = tours_[source].length - tours_[path.back()].length;
          const double per_cell =
              static_cast<double>(tours_[source].length) / std::max<std::size_t>(1, regions_[source].size());
          const long cells = std::max<long>(1, std::lround(gap / (2.0 * per_cell)));
          for (int halving = 0; halving <= 1 + level && !kept && attempts < attempts_cap; ++halving) {
            const long moved = cells >> halving;
            if (moved < 1 || (halving > 0 && moved == (cells >> (halving - 1)))) break;
            ++attempts;
            const std::uint32_t seed =
                options_.seed + 104729u * static_cast<std::uint32_t>(cycle + 1) + static_cast<std::uint32_t>(attempts);
            int status = tryChain(regions, path, moved, /*simple=*/false, seed);
            if (status < 0) status = tryChain(regions, path, moved, /*simple=*/true, seed);
            kept = status > 0;
            if (deadline_.passed()) return;
          }
          if (kept || attempts >= attempts_cap) break;
        }
      }
    }
  }

  /// Each cell's region (a shared start: the smallest robot index) and the regions each one can give cells to.
  struct RegionGraph {
    std::vector<int> owner;
    std::vector<std::vector<int>> neighbours;  ///< regions next to a cell of the region that is no start (so that
                                               ///< the region can give it to them), increasing index
  };

  RegionGraph regionGraph() const {
    RegionGraph result;
    result.owner.assign(graph_.cellCount(), -1);
    for (int i = robots_ - 1; i >= 0; --i) {
      for (VertexId v : regions_[i]) result.owner[v] = i;
    }
    result.neighbours.assign(robots_, std::vector<int>());
    for (VertexId v : graph_.vertices()) {
      const int a = result.owner[v];
      if (a < 0 || is_start_[v]) continue;
      for (VertexId w : graph_.neighbours(v)) {
        const int b = result.owner[w];
        if (b >= 0 && b != a) result.neighbours[a].push_back(b);
      }
    }
    for (std::vector<int>& n : result.neighbours) {
      std::sort(n.begin(), n.end());
      n.erase(std::unique(n.begin(), n.end()), n.end());
    }
    return result;
  }

  /// Paths source .. target in the region graph (breadth-first, neighbours by increasing tour length) to the
  /// `count` nearest regions whose tour is shorter than the source's by more than 2 moves (fewest hops first, then
  /// shortest tour), at most kMaxChainHops hops, through regions small enough for one matrix.
  std::vector<std::vector<int>> chainPaths(const RegionGraph& regions, int source, int count) const {
    std::vector<int> parent(static_cast<std::size_t>(robots_), -2);
    std::vector<int> hops(static_cast<std::size_t>(robots_), 0);
    std::vector<int> queue{source};
    parent[source] = -1;
    std::vector<std::pair<std::pair<int, long>, int>> targets;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int a = queue[head];
      if (a != source && tours_[a].length + 2 < tours_[source].length &&
          static_cast<int>(regions_[a].size()) < kMaxRegionMatrixVertices) {
        targets.push_back({{hops[a], tours_[a].length}, a});
      }
      if (hops[a] >= kMaxChainHops) continue;
      std::vector<int> next = regions.neighbours[a];
      std::stable_sort(next.begin(), next.end(), [&](int x, int y) { return tours_[x].length < tours_[y].length; });
      for (int b : next) {
        if (parent[b] != -2 || static_cast<int>(regions_[b].size()) > kMaxRegionMatrixVertices) continue;
        parent[b] = a;
        hops[b] = hops[a] + 1;
        queue.push_back(b);
      }
    }
    std::stable_sort(targets.begin(), targets.end(),
                     [](const std::pair<std::pair<int, long>, int>& x, const std::pair<std::pair<int, long>, int>& y) {
                       return x.first < y.first;
                     });
    std::vector<std::vector<int>> paths;
    for (std::size_t t = 0; t < targets.size() && static_cast<int>(paths.size()) < count; ++t) {
      std::vector<int> path;
      for (int a = targets[t].second; a >= 0; a = parent[a]) path.push_back(a);
      std::reverse(path.begin(), path.end());
      paths.push_back(std::move(path));
    }
    return paths;
  }

  /// Moves `cells` cells along `path` (each region gives the cells nearest to the next one, breadth-first from
  /// their common border, plus whatever that cuts off from its start, at most 2 x cells + 2), re-solves the tours of
  /// the path's regions and keeps the result when leximax-shorter. With `simple`, each region gives its cells one at a
  /// time, each a simple point of the region as it is by then and next to the receiver, so that nothing is cut off.
  /// Returns 1 when kept, 0 when re-solved and dropped, -1 when the cells could not be moved.
  int tryChain(const RegionGraph& regions, const std::vector<int>& path, long cells, bool simple, std::uint32_t seed) {
    std::vector<int> owner = regions.owner;
    std::vector<int> mark(graph_.cellCount(), -1);  // BFS marks, by step
    for (std::size_t j = 0; j + 1 < path.size(); ++j) {
      const int a = path[j];
      const int b = path[j + 1];
      // Breadth-first from a's cells next to b, within a, never through a start.
      std::vector<VertexId> order;
      for (VertexId v : regions_[a]) {
        if (owner[v] != a || is_start_[v]) continue;
        for (VertexId w : graph_.neighbours(v)) {
          if (owner[w] == b) {
            order.push_back(v);
            mark[v] = static_cast<int>(j);
            break;
          }
        }
      }
      long taken = 0;
      if (simple) {
        auto inside_a = [&](VertexId u) { return owner[u] == a || u == starts_[a]; };
        for (std::size_t head = 0; head < order.size() && taken < cells; ++head) {
          const VertexId v = order[head];
          if (owner[v] != a || !isSimplePoint(graph_.map(), v, inside_a)) continue;
          bool touches_b = false;
          for (VertexId w : graph_.neighbours(v)) touches_b = touches_b || owner[w] == b;
          if (!touches_b) continue;
          owner[v] = b;
          ++taken;
          for (VertexId w : graph_.neighbours(v)) {
            if (owner[w] == a && !is_start_[w] && mark[w] != static_cast<int>(j)) {
              mark[w] = static_cast<int>(j);
              order.push_back(w);
            }
          }
        }
      } else {
        for (std::size_t head = 0; head < order.size() && static_cast<long>(order.size()) < cells; ++head) {
          for (VertexId w : graph_.neighbours(order[head])) {
            if (owner[w] == a && !is_start_[w] && mark[w] != static_cast<int>(j)) {
              mark[w] = static_cast<int>(j);
              order.push_back(w);
            }
          }
        }
        if (static_cast<long>(order.size()) > cells) order.resize(static_cast<std::size_t>(cells));
        for (VertexId v : order) owner[v] = b;
        taken = static_cast<long>(order.size());
      }
      if (taken == 0) return -1;
      // Whatever a's start no longer reaches goes to b as well (it touches the moved cells).
      std::vector<char> reached(graph_.cellCount(), 0);
      std::vector<VertexId> stack{starts_[a]};
      reached[starts_[a]] = 1;
      long kept_cells = 0;
      while (!stack.empty()) {
        const VertexId v = stack.back();
        stack.pop_back();
        ++kept_cells;
        for (VertexId w : graph_.neighbours(v)) {
          if (owner[w] == a && !reached[w]) {
            reached[w] = 1;
            stack.push_back(w);
          }
        }
      }
      long moved = taken;
      for (VertexId v : regions_[a]) {
        if (owner[v] == a && !reached[v] && v != starts_[a]) {
          owner[v] = b;
          ++moved;
        }
      }
      // cells a got from the previous step are in `owner` but not in regions_[a]: check them too
      if (j > 0) {
        for (VertexId v : regions_[path[j - 1]]) {
          if (owner[v] == a && !reached[v]) {
            owner[v] = b;
            ++moved;
          }
        }
      }
      if (moved > 2 * cells + 2 || kept_cells < 2) return -1;
    }
    // The path's new regions (a shared start stays in every region that had it).
    std::vector<std::vector<VertexId>> changed(path.size());
    std::vector<int> slot(static_cast<std::size_t>(robots_), -1);
    for (std::size_t j = 0; j < path.size(); ++j) slot[path[j]] = static_cast<int>(j);
    for (int a : path) {
      for (VertexId v : regions_[a]) {
        if (owner[v] >= 0 && slot[owner[v]] >= 0) changed[slot[owner[v]]].push_back(v);
      }
    }
    for (std::size_t j = 0; j < path.size(); ++j) {
      changed[j].push_back(starts_[path[j]]);
      std::sort(changed[j].begin(), changed[j].end());
      changed[j].erase(std::unique(changed[j].begin(), changed[j].end()), changed[j].end());
      if (static_cast<int>(changed[j].size()) > kMaxRegionMatrixVertices) return -1;
    }
    // Re-solve every tour of the path.
    std::vector<RegionTour> tours(path.size());
    std::vector<std::unique_ptr<RegionMatrix>> matrices(path.size());
    ++chains_tried_;
    parallelFor(static_cast<int>(path.size()), threads_, [&](int j, int) {
      if (deadline_.passed()) return;
      matrices[j].reset(new RegionMatrix(graph_, changed[j]));
      tours[j] =
          resolvedTour(*matrices[j], tours_[path[j]].tour, starts_[path[j]], seed + static_cast<std::uint32_t>(j));
    });
    if (deadline_.passed()) return 0;  // cut short: dropped
    std::vector<long> before;
    std::vector<long> after;
    for (int i = 0; i < robots_; ++i) {
      before.push_back(tours_[i].length);
      after.push_back(slot[i] >= 0 ? tours[slot[i]].length : tours_[i].length);
    }
    std::sort(before.rbegin(), before.rend());
    std::sort(after.rbegin(), after.rend());
    if (!(after < before)) return 0;
    for (std::size_t j = 0; j < path.size(); ++j) {
      const int i = path[j];
      regions_[i] = std::move(changed[j]);
      tours_[i] = std::move(tours[j]);
      keys_[i] = next_key_++;
      matrices_.put(keys_[i], std::move(matrices[j]));
    }
    ++chains_kept_;
    return 1;
  }

  /// A region's tour after a chain: `previous` without the vertices that left, the new ones inserted at their
  /// cheapest place, then improveSingleTour with kChainKicksPerVertex kicks per vertex.
  RegionTour resolvedTour(const RegionMatrix& matrix, const Path& previous, VertexId start, std::uint32_t seed) const {
    const NavigationGraph& sub = matrix.sub;
    std::vector<char> in_tour(graph_.cellCount(), 0);
    Path tour{start};
    in_tour[start] = 1;
    for (VertexId v : previous) {
      if (matrix.own[v] && !in_tour[v]) {  // the region's own cells only, not its margin
        in_tour[v] = 1;
        tour.push_back(v);
      }
    }
    tour.push_back(start);
    long own_cells = 0;
    for (VertexId v : sub.vertices()) {
      if (!matrix.own[v]) continue;
      ++own_cells;
      if (in_tour[v]) continue;
      in_tour[v] = 1;
      const int dv = sub.denseIndex(v);
      std::size_t best = 1;
      long best_cost = std::numeric_limits<long>::max();
      for (std::size_t k = 1; k < tour.size(); ++k) {
        const int du = sub.denseIndex(tour[k - 1]);
        const int dw = sub.denseIndex(tour[k]);
        const long cost = static_cast<long>(matrix.paths.denseDistance(du, dv)) + matrix.paths.denseDistance(dv, dw) -
                          matrix.paths.denseDistance(du, dw);
        if (cost < best_cost) {
          best_cost = cost;
          best = k;
        }
      }
      tour.insert(tour.begin() + static_cast<std::ptrdiff_t>(best), v);
    }
    TourSearchOptions options;
    options.time_limit_s = std::max(0.0, deadline_.secondsLeft());
    options.max_kicks = kChainKicksPerVertex * own_cells;
    options.seed = seed;
    RegionTour result;
    result.tour = std::move(tour);
    improveSingleTour(&result.tour, matrix.paths, options);
    result.walk = expandTour(result.tour, matrix.paths);
    result.length = pathLength(result.walk);
    return result;
  }

  /// The deadline of one round of boundary moves: a share of the reference budget, or the run's own deadline when
  /// the phases are limited by work only.
  Deadline phaseDeadline() const {
    return options_.work_only ? deadline_ : deadline_.within(kMovesBudgetShare * reference_s_);
  }

  static long longestOf(const std::vector<RegionTour>& tours) {
    long value = 0;
    for (const RegionTour& t : tours) value = std::max(value, t.length);
    return value;
  }
  long longest() const { return longestOf(tours_); }

  OfflinePlan assemble() const {
    OfflinePlan plan;
    plan.starts = starts_;
    std::vector<char> visited(graph_.cellCount(), 0);
    for (int i = 0; i < robots_; ++i) {
      plan.tours.push_back(tours_[i].tour);
      plan.walks.push_back(tours_[i].walk);
      for (VertexId v : tours_[i].walk) visited[v] = 1;
    }
    for (VertexId v : graph_.vertices()) plan.unvisited += visited[v] ? 0 : 1;
    plan.status = plan.unvisited == 0 ? PlanStatus::kComplete : PlanStatus::kStuck;
    return plan;
  }

  const NavigationGraph& graph_;
  const std::vector<VertexId>& starts_;
  const PartitionOptions& options_;
  const int robots_;
  const Stopwatch elapsed_;
  const Deadline deadline_;
  const double reference_s_;  ///< the budget the phase limits are shares of [s] (at most kReferenceBudgetSeconds)
  const int threads_;
  std::vector<std::vector<VertexId>> regions_;
  std::vector<RegionTour> tours_;
  RegionMatrixCache matrices_;
  std::vector<int> keys_;       ///< cache key of each region's current cells
  std::vector<char> is_start_;  ///< per cell id: 1 for a start
  const int bound_;             ///< options_.lower_bound, else the counting part of closedWalkLowerBound
  std::uint32_t slices_ = 0;
  long first_longest_ = 0;
  int chains_tried_ = 0;
  int chains_kept_ = 0;
  int next_key_ = 1 << 30;  ///< cache keys of regions changed by chains
  int move_halvings_ = 0;   ///< halvings of the next round's move cap (rounds dropped in a row)
};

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
  PartitionSearch search(graph, starts, options);
  return search.run();
}

std::vector<VertexId> regionWithMargin(const NavigationGraph& graph, const std::vector<VertexId>& region,
                                       int max_layers, std::size_t max_margin) {
  const std::size_t limit =
      std::min<std::size_t>(kMaxRegionMatrixVertices, region.size() + std::min(region.size(), max_margin));
  std::vector<char> seen(graph.cellCount(), 0);
  std::vector<VertexId> cells = region;
  for (VertexId v : region) seen[v] = 1;
  std::size_t layer_begin = 0;
  for (int layer = 0; layer < max_layers && cells.size() < limit; ++layer) {
    const std::size_t layer_end = cells.size();
    for (std::size_t k = layer_begin; k < layer_end && cells.size() < limit; ++k) {
      for (VertexId w : graph.neighbours(cells[k])) {
        if (seen[w] || cells.size() >= limit) continue;
        seen[w] = 1;
        cells.push_back(w);
      }
    }
    if (cells.size() == layer_end) break;  // nothing more around the region
    layer_begin = layer_end;
  }
  return cells;
}

}  // namespace swarm_coverage
