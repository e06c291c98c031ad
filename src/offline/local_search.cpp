#include "swarm_coverage/offline/local_search.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <stdexcept>
#include <utility>

#include "swarm_coverage/core/deadline.h"
#include "swarm_coverage/core/seeded_random.h"
#include "swarm_coverage/offline/tour_search.h"

namespace swarm_coverage {
namespace {

/// How many of the longest tours (ties included) the descent moves chains and vertices out of.
constexpr std::size_t kInterTourSources = 3;

/// Leximax order restricted to the two tours a move changes: the other lengths are common to both sides.
bool pairImproves(long new_a, long new_b, long old_a, long old_b) {
  const long new_max = std::max(new_a, new_b);
  const long old_max = std::max(old_a, old_b);
  if (new_max != old_max) return new_max < old_max;
  return std::min(new_a, new_b) < std::min(old_a, old_b);
}

std::vector<long> sortedDescending(std::vector<long> lengths) {
  std::sort(lengths.begin(), lengths.end(), std::greater<long>());
  return lengths;
}

class Search {
 public:
  Search(std::vector<Path>* tours, const AllPairsPaths& paths, const LocalSearchOptions& options)
      : tours_(*tours),
        paths_(paths),
        options_(options),
        deadline_(Deadline::after(options.time_limit_s)),
        random_(options.seed) {
    for (const Path& t : tours_) {
      if (t.size() < 2 || t.front() != t.back()) throw std::invalid_argument("improveTours: a tour is not closed");
      long length = 0;
      for (std::size_t k = 1; k < t.size(); ++k) length += checked(t[k - 1], t[k]);
      lengths_.push_back(length);
    }
  }

  LocalSearchStats run() {
    LocalSearchStats stats;
    stats.initial_max = maxLength();
    stats.converged = descend();
    if (options_.perturb && stats.converged) perturbUntilDeadline(&stats);
    stats.final_max = maxLength();
    stats.moves = moves_;
    return stats;
  }

 private:
  /// Tour vertices are vertices of the matrix's graph (checked when the lengths are first summed), so the
  /// unchecked inline lookup is enough; the virtual, out-of-line distance() took most of the search's time.
  long d(VertexId a, VertexId b) const {
    const NavigationGraph& graph = paths_.graph();
    return paths_.denseDistance(graph.denseIndex(a), graph.denseIndex(b));
  }
  long checked(VertexId a, VertexId b) const {
    const int value = paths_.distance(a, b);
    if (value < 0) throw std::invalid_argument("improveTours: two tour vertices are not connected");
    return value;
  }
  bool timeUp() const { return deadline_.passed(); }
  long maxLength() const { return lengths_.empty() ? 0 : *std::max_element(lengths_.begin(), lengths_.end()); }

  /// Descends with all moves until none improves; false when the time ran out first. The intra-tour moves are
  /// those of improveSingleTour (tour_search.h: candidate-list 2-opt and or-opt), run on the tours that
  /// changed since they were last descended.
  bool descend() {
    std::vector<char> dirty(tours_.size(), 1);
    for (;;) {
      bool improved = false;
      for (std::size_t r = 0; r < tours_.size(); ++r) {
        if (dirty[r] && intraTour(r)) improved = true;
        dirty[r] = 0;
        if (timeUp()) return false;
      }
      std::vector<int> order(tours_.size());
      for (std::size_t r = 0; r < order.size(); ++r) order[r] = static_cast<int>(r);
      std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return lengths_[x] > lengths_[y]; });
      // Sources of inter-tour moves: the longest tours only (length >= the kInterTourSources-th largest, ties
      // included), where a move can shorten the plan; scanning every tour made each descent O(N) times slower.
      const long threshold = lengths_[order[std::min(order.size(), kInterTourSources) - 1]];
      for (int a : order) {
        if (lengths_[a] < threshold) break;
        int b = -1;
        if (relocate(a, &b) || exchange(a, &b)) {
          improved = true;
          dirty[a] = 1;
          dirty[b] = 1;
          break;  // lengths changed: re-run the intra-tour moves and re-rank
        }
        if (timeUp()) return false;
      }
      if (!improved) return true;
      if (timeUp()) return false;
    }
  }

  /// Descends tour r alone (improveSingleTour without kicks); true when it got shorter.
  bool intraTour(std::size_t r) {
    Path& t = tours_[r];
    if (t.size() < 5) return false;  // fewer than 4 distinct vertices: nothing to reorder
    TourSearchOptions options;
    options.max_segment = options_.max_segment;
    options.time_limit_s = 0.0;  // descent only
    const TourSearchStats stats = improveSingleTour(&t, paths_, options);
    if (stats.final_length >= lengths_[r]) return false;
    moves_ += stats.moves;
    lengths_[r] = stats.final_length;
    return true;
  }

  /// Cheapest insertion of chain (first..last) into tour b: (cost, position, reversed).
  void bestInsertion(const Path& b, VertexId first, VertexId last, long* cost, int* position, bool* reversed) const {
    *cost = -1;
    for (int j = 1; j < static_cast<int>(b.size()); ++j) {
      const long base = d(b[j - 1], b[j]);
      const long forward = d(b[j - 1], first) + d(last, b[j]) - base;
      const long backward = d(b[j - 1], last) + d(first, b[j]) - base;
      if (*cost < 0 || forward < *cost) {
        *cost = forward;
        *position = j;
        *reversed = false;
      }
      if (backward < *cost) {
        *cost = backward;
        *position = j;
        *reversed = true;
      }
    }
  }

  /// Moves one chain of tour a to the best position of another tour *b when leximax improves.
  bool relocate(int a, int* changed) {
    Path& ta = tours_[a];
    for (int k = 1; k <= options_.max_segment; ++k) {
      for (int i = 1; i + k - 1 <= static_cast<int>(ta.size()) - 2; ++i) {
        const VertexId first = ta[i];
        const VertexId last = ta[i + k - 1];
        long inside = 0;  // the chain's own edges move with it
        for (int q = i + 1; q < i + k; ++q) inside += d(ta[q - 1], ta[q]);
        const long gain = d(ta[i - 1], first) + d(last, ta[i + k]) - d(ta[i - 1], ta[i + k]) + inside;
        if (gain <= 0) continue;
        for (std::size_t b = 0; b < tours_.size(); ++b) {
          if (static_cast<int>(b) == a) continue;
          if (d(tours_[b].front(), first) < 0) continue;  // another component
          long cost = 0;
          int position = 0;
          bool reversed = false;
          bestInsertion(tours_[b], first, last, &cost, &position, &reversed);
          cost += inside;
          if (!pairImproves(lengths_[a] - gain, lengths_[b] + cost, lengths_[a], lengths_[b])) continue;
          Path chain(ta.begin() + i, ta.begin() + i + k);
          if (reversed) std::reverse(chain.begin(), chain.end());
          ta.erase(ta.begin() + i, ta.begin() + i + k);
          tours_[b].insert(tours_[b].begin() + position, chain.begin(), chain.end());
          lengths_[a] -= gain;
          lengths_[b] += cost;
          ++moves_;
          *changed = static_cast<int>(b);
          return true;
        }
      }
    }
    return false;
  }

  /// Swaps one vertex of tour a with one of another tour *b when leximax improves.
  bool exchange(int a, int* changed) {
    Path& ta = tours_[a];
    for (std::size_t b = 0; b < tours_.size(); ++b) {
      if (static_cast<int>(b) == a) continue;
      Path& tb = tours_[b];
      for (int i = 1; i + 1 < static_cast<int>(ta.size()); ++i) {
        const VertexId v = ta[i];
        const long out_a = d(ta[i - 1], v) + d(v, ta[i + 1]);
        for (int j = 1; j + 1 < static_cast<int>(tb.size()); ++j) {
          const VertexId u = tb[j];
          const long new_a = lengths_[a] - out_a + d(ta[i - 1], u) + d(u, ta[i + 1]);
          const long new_b = lengths_[b] - d(tb[j - 1], u) - d(u, tb[j + 1]) + d(tb[j - 1], v) + d(v, tb[j + 1]);
          if (d(ta[i - 1], u) < 0 || d(tb[j - 1], v) < 0) continue;
          if (!pairImproves(new_a, new_b, lengths_[a], lengths_[b])) continue;
          std::swap(ta[i], tb[j]);
          lengths_[a] = new_a;
          lengths_[b] = new_b;
          ++moves_;
          *changed = static_cast<int>(b);
          return true;
        }
      }
    }
    return false;
  }

  std::size_t randomBelow(std::size_t bound) {
    return bound == 0 ? 0 : random_.below(static_cast<std::uint32_t>(bound));
  }

  /// Ruin and recreate around a random vertex of a longest tour, then descend; keep the best.
  void perturbUntilDeadline(LocalSearchStats* stats) {
    std::vector<Path> best_tours = tours_;
    std::vector<long> best_lengths = lengths_;
    std::vector<long> best_key = sortedDescending(lengths_);
    std::size_t total = 0;
    for (const Path& t : tours_) total += t.size() - 2;
    if (total == 0) return;
    while (!timeUp() && (options_.max_rounds < 0 || stats->rounds < options_.max_rounds) &&
           (options_.target_max <= 0 || maxLength() > options_.target_max)) {
      ++stats->rounds;
      // A random movable vertex of a longest tour.
      const long longest = maxLength();
      std::vector<int> longest_tours;
      for (std::size_t r = 0; r < tours_.size(); ++r) {
        if (lengths_[r] == longest && tours_[r].size() > 2) longest_tours.push_back(static_cast<int>(r));
      }
      if (longest_tours.empty()) break;
      const Path& source = tours_[longest_tours[randomBelow(longest_tours.size())]];
      const VertexId centre = source[1 + randomBelow(source.size() - 2)];
      // Remove the `count` tour vertices nearest to it from every tour.
      const std::size_t count = std::min<std::size_t>(
          total, 3 + randomBelow(std::max<std::size_t>(4, std::min<std::size_t>(total / 10, 40))));
      std::vector<std::pair<long, VertexId>> near;
      for (const Path& t : tours_) {
        for (std::size_t k = 1; k + 1 < t.size(); ++k) {
          const long dist = d(centre, t[k]);
          if (dist >= 0) near.emplace_back(dist, t[k]);
        }
      }
      std::sort(near.begin(), near.end());
      near.resize(std::min(near.size(), count));
      std::vector<VertexId> removed;
      for (const auto& entry : near) removed.push_back(entry.second);
      std::sort(removed.begin(), removed.end());
      for (std::size_t r = 0; r < tours_.size(); ++r) {
        Path& t = tours_[r];
        Path kept{t.front()};
        for (std::size_t k = 1; k + 1 < t.size(); ++k) {
          if (!std::binary_search(removed.begin(), removed.end(), t[k])) kept.push_back(t[k]);
        }
        kept.push_back(t.back());
        t = kept;
        lengths_[r] = 0;
        for (std::size_t k = 1; k < t.size(); ++k) lengths_[r] += d(t[k - 1], t[k]);
      }
      recreate(&removed);
      const bool finished = descend();
      const std::vector<long> key = sortedDescending(lengths_);
      if (key < best_key) {
        best_key = key;
        best_tours = tours_;
        best_lengths = lengths_;
      } else {
        tours_ = best_tours;
        lengths_ = best_lengths;
      }
      if (!finished) break;
    }
    tours_ = best_tours;
    lengths_ = best_lengths;
  }

  /// Reinserts vertices by min-max cheapest insertion (Algorithm 6's criterion): repeatedly the vertex, tour
  /// and position giving the shortest resulting tour.
  void recreate(std::vector<VertexId>* pending) {
    while (!pending->empty()) {
      long best_value = -1;
      long best_cost = 0;
      std::size_t best_k = 0;
      std::size_t best_r = 0;
      int best_position = 0;
      for (std::size_t k = 0; k < pending->size(); ++k) {
        const VertexId v = (*pending)[k];
        for (std::size_t r = 0; r < tours_.size(); ++r) {
          if (d(tours_[r].front(), v) < 0) continue;
          long cost = 0;
          int position = 0;
          bool reversed = false;
          bestInsertion(tours_[r], v, v, &cost, &position, &reversed);
          const long value = lengths_[r] + cost;
          if (best_value < 0 || value < best_value || (value == best_value && cost < best_cost)) {
            best_value = value;
            best_cost = cost;
            best_k = k;
            best_r = r;
            best_position = position;
          }
        }
      }
      if (best_value < 0) throw std::invalid_argument("improveTours: a vertex cannot be reached by any tour");
      tours_[best_r].insert(tours_[best_r].begin() + best_position, (*pending)[best_k]);
      lengths_[best_r] = best_value;
      pending->erase(pending->begin() + best_k);
    }
  }

  std::vector<Path>& tours_;
  const AllPairsPaths& paths_;
  LocalSearchOptions options_;
  Deadline deadline_;
  SeededRandom random_;
  std::vector<long> lengths_;
  long moves_ = 0;
};

}  // namespace

long denseTourLength(const Path& tour, const AllPairsPaths& paths) {
  const NavigationGraph& graph = paths.graph();
  long length = 0;
  for (std::size_t k = 1; k < tour.size(); ++k) {
    length += paths.denseDistance(graph.denseIndex(tour[k - 1]), graph.denseIndex(tour[k]));
  }
  return length;
}

Path withCheapestInsertion(const Path& tour, VertexId v, const AllPairsPaths& paths) {
  const NavigationGraph& graph = paths.graph();
  auto d = [&](VertexId a, VertexId b) { return paths.denseDistance(graph.denseIndex(a), graph.denseIndex(b)); };
  std::size_t best_at = 1;
  long best_cost = -1;
  for (std::size_t k = 1; k < tour.size(); ++k) {
    const long cost = d(tour[k - 1], v) + d(v, tour[k]) - d(tour[k - 1], tour[k]);
    if (best_cost < 0 || cost < best_cost) {
      best_cost = cost;
      best_at = k;
    }
  }
  Path result = tour;
  result.insert(result.begin() + static_cast<std::ptrdiff_t>(best_at), v);
  return result;
}

int transferFromLongest(std::vector<Path>* tours, const AllPairsPaths& paths, long max_trials, const Deadline& deadline,
                        long kicks_per_entry) {
  std::vector<Path>& t = *tours;
  if (t.size() < 2) return 0;
  const NavigationGraph& graph = paths.graph();
  std::vector<long> lengths;
  std::vector<int> owner(static_cast<std::size_t>(graph.cellCount()), -1);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i].size() < 2 || t[i].front() != t[i].back()) {
      throw std::invalid_argument("transferFromLongest: a tour is not closed");
    }
    lengths.push_back(denseTourLength(t[i], paths));
    for (VertexId v : t[i]) owner[v] = static_cast<int>(i);
  }
  // Descent, then kicks capped by count (the budget set beyond reach): deterministic and never cut.
  auto resolve = [&](Path* tour) {
    if (tour->size() < 4) return;
    TourSearchOptions options;
    options.time_limit_s = kicks_per_entry > 0 ? 1e9 : 0.0;
    options.max_kicks = kicks_per_entry * static_cast<long>(tour->size());
    improveSingleTour(tour, paths, options);
  };
  long trials = 0;
  int applied = 0;
  bool moved = true;
  while (moved && trials < max_trials && !deadline.passed()) {
    moved = false;
    const std::size_t i = static_cast<std::size_t>(std::max_element(lengths.begin(), lengths.end()) - lengths.begin());
    const VertexId start = t[i].front();
    // Entry k alone, then entries k and k + 1 together when they are grid neighbours (a domino: on a grid, a closed
    // walk often gets 2 moves shorter only when two cells leave it).
    for (std::size_t k = 1; k + 1 < t[i].size() && !moved && trials < max_trials && !deadline.passed(); ++k) {
      for (std::size_t count = 1; count <= 2 && !moved && trials < max_trials && !deadline.passed(); ++count) {
        if (k + count >= t[i].size()) break;
        const VertexId v = t[i][k];
        const VertexId w = t[i][k + count - 1];
        if (v == start || w == start || (count == 2 && paths.distance(v, w) != 1)) continue;
        std::vector<int> targets;  // the other tours next to the moved cells, in neighbour order
        for (VertexId cell : {v, w}) {
          for (VertexId u : graph.neighbours(cell)) {
            const int j = owner[u];
            if (j >= 0 && j != static_cast<int>(i) && std::find(targets.begin(), targets.end(), j) == targets.end()) {
              targets.push_back(j);
            }
          }
        }
        if (targets.empty()) continue;
        ++trials;
        Path shorter = t[i];
        shorter.erase(shorter.begin() + static_cast<std::ptrdiff_t>(k),
                      shorter.begin() + static_cast<std::ptrdiff_t>(k + count));
        resolve(&shorter);
        const long shorter_length = denseTourLength(shorter, paths);
        if (shorter_length >= lengths[i]) continue;  // the longest tour must get shorter
        for (int j : targets) {
          ++trials;
          Path longer = withCheapestInsertion(t[j], v, paths);
          if (count == 2) longer = withCheapestInsertion(longer, w, paths);
          resolve(&longer);
          const long longer_length = denseTourLength(longer, paths);
          if (pairImproves(shorter_length, longer_length, lengths[i], lengths[j])) {
            t[i] = std::move(shorter);
            t[j] = std::move(longer);
            lengths[i] = shorter_length;
            lengths[j] = longer_length;
            owner[v] = j;
            owner[w] = j;
            ++applied;
            moved = true;
            break;
          }
          if (trials >= max_trials || deadline.passed()) break;
        }
      }
    }
  }
  return applied;
}

namespace {

/// The chains of resplitChainsFromLongest (local_search.h).
class ChainResplit {
 public:
  ChainResplit(std::vector<Path>* tours, const AllPairsPaths& paths, long max_trials, const Deadline& deadline,
               long kicks_per_entry, int max_depth)
      : t_(*tours),
        paths_(paths),
        graph_(paths.graph()),
        max_trials_(max_trials),
        deadline_(deadline),
        kicks_per_entry_(kicks_per_entry),
        max_depth_(max_depth),
        mark_(static_cast<std::size_t>(graph_.cellCount()), 0),
        owner_(static_cast<std::size_t>(graph_.cellCount()), -1),
        depth_of_(static_cast<std::size_t>(graph_.cellCount()), -1) {
    for (const Path& tour : t_) {
      if (tour.size() < 2 || tour.front() != tour.back()) {
        throw std::invalid_argument("resplitChainsFromLongest: a tour is not closed");
      }
      lengths_.push_back(denseTourLength(tour, paths_));
    }
  }

  int run() {
    int applied = 0;
    while (t_.size() >= 2 && !exhausted()) {
      std::fill(owner_.begin(), owner_.end(), -1);
      for (std::size_t r = 0; r < t_.size(); ++r) {
        for (VertexId v : t_[r]) owner_[v] = static_cast<int>(r);
      }
      // Each of the longest tours in turn (ties: shortening any one of them makes the plan leximax-shorter).
      limit_ = *std::max_element(lengths_.begin(), lengths_.end());
      std::vector<std::pair<int, Path>> changes;
      for (std::size_t i = 0; i < t_.size() && changes.empty() && !exhausted(); ++i) {
        if (lengths_[i] != limit_) continue;
        std::vector<int> chain{static_cast<int>(i)};
        if (!unload(static_cast<int>(i), t_[i], &chain, max_depth_, &changes)) changes.clear();
      }
      if (changes.empty()) break;
      for (auto& change : changes) {
        lengths_[change.first] = denseTourLength(change.second, paths_);
        t_[change.first] = std::move(change.second);
      }
      ++applied;
    }
    return applied;
  }

 private:
  bool exhausted() const { return trials_ >= max_trials_ || deadline_.passed(); }

  /// Descent, then kicks capped by count (the budget set beyond reach): deterministic and never cut.
  long resolve(Path* tour) {
    ++trials_;
    if (tour->size() >= 4) {
      TourSearchOptions options;
      options.time_limit_s = kicks_per_entry_ > 0 ? 1e9 : 0.0;
      options.max_kicks = kicks_per_entry_ * static_cast<long>(tour->size());
      improveSingleTour(tour, paths_, options);
    }
    return denseTourLength(*tour, paths_);
  }

  /// The closed tour from `start` through `cells`: the entries of `order` that are in `cells`, in their order, then
  /// the rest of `cells` where they add least, in the order given.
  Path tourThrough(VertexId start, const Path& order, const std::vector<VertexId>& cells) {
    for (VertexId v : cells) mark_[v] = 1;
    Path tour{start};
    for (VertexId v : order) {
      if (v != start && mark_[v] == 1) {
        tour.push_back(v);
        mark_[v] = 2;  // kept once
      }
    }
    tour.push_back(start);
    for (VertexId v : cells) {
      if (mark_[v] == 1) tour = withCheapestInsertion(tour, v, paths_);
      mark_[v] = 0;
    }
    return tour;
  }

  /// Brings tour a (now `tour_a`) below limit_ by a split with a neighbouring tour off the chain, that tour in turn
  /// unloaded further along when the split leaves it at or above limit_ (at most `depth` splits). On success the new
  /// tours are appended to `changes`.
  bool unload(int a, const Path& tour_a, std::vector<int>* chain, int depth,
              std::vector<std::pair<int, Path>>* changes) {
    const VertexId sa = tour_a.front();
    std::vector<int> partners;  // the tours next to tour a and off the chain, shortest first
    for (VertexId v : tour_a) {
      for (VertexId u : graph_.neighbours(v)) {
        const int j = owner_[u];
        if (j >= 0 && t_[j].front() != sa && std::find(chain->begin(), chain->end(), j) == chain->end() &&
            std::find(partners.begin(), partners.end(), j) == partners.end()) {
          partners.push_back(j);
        }
      }
    }
    std::stable_sort(partners.begin(), partners.end(), [&](int x, int y) { return lengths_[x] < lengths_[y]; });
    for (int j : partners) {
      const VertexId sj = t_[j].front();
      std::vector<VertexId> movable;  // tour a's cells but the two starts, each once
      for (VertexId v : tour_a) {
        if (v != sa && v != sj && mark_[v] == 0) {
          mark_[v] = 1;
          movable.push_back(v);
        }
      }
      // Two rankings of the movable cells, the first `delta` of which go to j: peeled from the boundary with j (grid
      // steps inside tour a from a cell next to j; the unreached last), and by d(s_j, v) - d(s_a, v) (a bisector);
      // ties farther from s_a first. The first delta that brings tour a below the limit is that ranking's split.
      std::vector<long> level(movable.size(), std::numeric_limits<long>::max());
      {
        std::vector<VertexId> frontier;  // every cell given a depth, so that depth_of_ is reset below
        std::vector<long>& depth_of = depth_of_;
        for (VertexId v : movable) {
          for (VertexId u : graph_.neighbours(v)) {
            if (owner_[u] == j && depth_of[v] < 0) {
              depth_of[v] = 0;
              frontier.push_back(v);
            }
          }
        }
        for (std::size_t q = 0; q < frontier.size(); ++q) {
          for (VertexId u : graph_.neighbours(frontier[q])) {
            if (mark_[u] == 1 && depth_of[u] < 0) {
              depth_of[u] = depth_of[frontier[q]] + 1;
              frontier.push_back(u);
            }
          }
        }
        for (std::size_t k = 0; k < movable.size(); ++k) {
          if (depth_of[movable[k]] >= 0) level[k] = depth_of[movable[k]];
        }
        for (VertexId v : frontier) depth_of[v] = -1;
      }
      for (VertexId v : movable) mark_[v] = 0;
      for (int ranking = 0; ranking < 2; ++ranking) {
        std::vector<std::pair<std::pair<long, long>, VertexId>> ranked;
        for (std::size_t k = 0; k < movable.size(); ++k) {
          const VertexId v = movable[k];
          const long to_a = paths_.distance(sa, v);
          ranked.push_back({{ranking == 0 ? level[k] : paths_.distance(sj, v) - to_a, -to_a}, v});
        }
        std::sort(ranked.begin(), ranked.end());
        std::vector<VertexId> sorted;
        for (const auto& entry : ranked) sorted.push_back(entry.second);
        const std::size_t own = sorted.size();
        for (std::size_t delta = 1; delta <= own; delta = delta < 4 ? delta + 1 : delta + delta / 2) {
          if (exhausted()) return false;
          if (delta > 4 && 2 * delta > own) break;
          const auto cut = sorted.begin() + static_cast<std::ptrdiff_t>(delta);
          std::vector<VertexId> kept(cut, sorted.end());
          Path new_a = tourThrough(sa, tour_a, kept);
          if (resolve(&new_a) >= limit_) continue;
          if (exhausted()) return false;
          std::vector<VertexId> given(sorted.begin(), cut);
          for (VertexId v : t_[j]) {
            if (v != sj) given.push_back(v);
          }
          Path new_j = tourThrough(sj, t_[j], given);
          const long length_j = resolve(&new_j);
          if (length_j < limit_) {
            changes->emplace_back(a, std::move(new_a));
            changes->emplace_back(j, std::move(new_j));
            return true;
          }
          if (depth > 1) {
            chain->push_back(j);
            changes->emplace_back(a, new_a);
            if (unload(j, new_j, chain, depth - 1, changes)) return true;
            changes->pop_back();
            chain->pop_back();
          }
          break;
        }
      }
    }
    return false;
  }

  std::vector<Path>& t_;
  const AllPairsPaths& paths_;
  const NavigationGraph& graph_;
  const long max_trials_;
  const Deadline& deadline_;
  const long kicks_per_entry_;
  const int max_depth_;
  std::vector<char> mark_;
  std::vector<int> owner_;
  std::vector<long> depth_of_;  ///< per cell: grid steps from the boundary with a partner (-1 between uses)
  std::vector<long> lengths_;
  long limit_ = 0;
  long trials_ = 0;
};

}  // namespace

int resplitChainsFromLongest(std::vector<Path>* tours, const AllPairsPaths& paths, long max_trials,
                             const Deadline& deadline, long kicks_per_entry, int max_depth) {
  if (tours == nullptr) throw std::invalid_argument("resplitChainsFromLongest: no tours");
  ChainResplit chains(tours, paths, max_trials, deadline, kicks_per_entry, std::max(1, max_depth));
  return chains.run();
}

LocalSearchStats improveTours(std::vector<Path>* tours, const AllPairsPaths& paths, const LocalSearchOptions& options) {
  if (tours == nullptr) throw std::invalid_argument("improveTours: no tours");
  Search search(tours, paths, options);
  return search.run();
}

}  // namespace swarm_coverage
