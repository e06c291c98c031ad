#include "swarm_coverage/offline/local_search.h"

#include <algorithm>
#include <functional>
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

/// Length of a closed tour by the matrix's unchecked dense lookup (its vertices are the matrix graph's).
long denseTourLength(const Path& tour, const AllPairsPaths& paths) {
  const NavigationGraph& graph = paths.graph();
  long length = 0;
  for (std::size_t k = 1; k < tour.size(); ++k) {
    length += paths.denseDistance(graph.denseIndex(tour[k - 1]), graph.denseIndex(tour[k]));
  }
  return length;
}

/// `tour` with `v` inserted where it adds the least length (between two consecutive entries).
Path withCheapestInsertion(const Path& tour, VertexId v, const AllPairsPaths& paths) {
  std::size_t best_at = 1;
  long best_cost = -1;
  for (std::size_t k = 1; k < tour.size(); ++k) {
    const long cost =
        paths.distance(tour[k - 1], v) + paths.distance(v, tour[k]) - paths.distance(tour[k - 1], tour[k]);
    if (best_cost < 0 || cost < best_cost) {
      best_cost = cost;
      best_at = k;
    }
  }
  Path result = tour;
  result.insert(result.begin() + static_cast<std::ptrdiff_t>(best_at), v);
  return result;
}

}  // namespace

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

LocalSearchStats improveTours(std::vector<Path>* tours, const AllPairsPaths& paths, const LocalSearchOptions& options) {
  if (tours == nullptr) throw std::invalid_argument("improveTours: no tours");
  Search search(tours, paths, options);
  return search.run();
}

}  // namespace swarm_coverage
