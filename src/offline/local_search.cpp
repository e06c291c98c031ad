#include "swarm_coverage/offline/local_search.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <utility>

#include "swarm_coverage/core/seeded_random.h"

namespace swarm_coverage {
namespace {

using Clock = std::chrono::steady_clock;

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

/// Now + `seconds` (negative or NaN: now), saturating at the clock's end instead of overflowing.
Clock::time_point deadlineAfter(double seconds) {
  const Clock::time_point now = Clock::now();
  const double limit = seconds > 0.0 ? seconds : 0.0;
  const double room = std::chrono::duration<double>(Clock::time_point::max() - now).count();
  if (!(limit < room - 1.0)) return Clock::time_point::max();
  return now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit));
}

class Search {
 public:
  Search(std::vector<Path>* tours, const ShortestPathSource& paths, const LocalSearchOptions& options)
      : tours_(*tours),
        paths_(paths),
        options_(options),
        deadline_(deadlineAfter(options.time_limit_s)),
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
  long d(VertexId a, VertexId b) const { return paths_.distance(a, b); }
  long checked(VertexId a, VertexId b) const {
    const int value = paths_.distance(a, b);
    if (value < 0) throw std::invalid_argument("improveTours: two tour vertices are not connected");
    return value;
  }
  bool timeUp() const { return Clock::now() >= deadline_; }
  long maxLength() const { return lengths_.empty() ? 0 : *std::max_element(lengths_.begin(), lengths_.end()); }

  /// Descends with all moves until none improves; false when the time ran out first.
  bool descend() {
    for (;;) {
      bool improved = false;
      for (std::size_t r = 0; r < tours_.size(); ++r) {
        while (twoOpt(r) || orOpt(r)) {
          improved = true;
          if (timeUp()) return false;
        }
        if (timeUp()) return false;
      }
      std::vector<int> order(tours_.size());
      for (std::size_t r = 0; r < order.size(); ++r) order[r] = static_cast<int>(r);
      std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return lengths_[x] > lengths_[y]; });
      for (int a : order) {
        if (relocate(a) || exchange(a)) {
          improved = true;
          break;  // lengths changed: re-run the intra-tour moves and re-rank
        }
        if (timeUp()) return false;
      }
      if (!improved) return true;
      if (timeUp()) return false;
    }
  }

  /// One pass of 2-opt over tour r (first improvement, scanning on).
  bool twoOpt(std::size_t r) {
    Path& t = tours_[r];
    const int m = static_cast<int>(t.size());
    bool improved = false;
    for (int i = 1; i + 1 < m - 1; ++i) {
      for (int j = i + 1; j <= m - 2; ++j) {
        const long delta = d(t[i - 1], t[j]) + d(t[i], t[j + 1]) - d(t[i - 1], t[i]) - d(t[j], t[j + 1]);
        if (delta < 0) {
          std::reverse(t.begin() + i, t.begin() + j + 1);
          lengths_[r] += delta;
          ++moves_;
          improved = true;
        }
      }
      if ((i & 63) == 0 && timeUp()) break;
    }
    return improved;
  }

  /// One pass of or-opt over tour r: a chain t[i..i+k-1] moved (possibly reversed) elsewhere in the tour.
  bool orOpt(std::size_t r) {
    Path& t = tours_[r];
    bool improved = false;
    for (int k = 1; k <= options_.max_segment; ++k) {
      for (int i = 1; i + k - 1 <= static_cast<int>(t.size()) - 2; ++i) {
        const int m = static_cast<int>(t.size());
        const VertexId first = t[i];
        const VertexId last = t[i + k - 1];
        if ((i & 63) == 0 && timeUp()) return improved;
        const long gain = d(t[i - 1], first) + d(last, t[i + k]) - d(t[i - 1], t[i + k]);
        if (gain <= 0) continue;
        long best = gain;
        int best_j = -1;
        bool best_reversed = false;
        for (int j = 1; j < m; ++j) {
          if (j >= i && j <= i + k) continue;  // edges touching the chain
          const long base = d(t[j - 1], t[j]);
          const long forward = d(t[j - 1], first) + d(last, t[j]) - base;
          const long backward = d(t[j - 1], last) + d(first, t[j]) - base;
          if (forward < best) {
            best = forward;
            best_j = j;
            best_reversed = false;
          }
          if (backward < best) {
            best = backward;
            best_j = j;
            best_reversed = true;
          }
        }
        if (best_j < 0) continue;
        Path chain(t.begin() + i, t.begin() + i + k);
        if (best_reversed) std::reverse(chain.begin(), chain.end());
        t.erase(t.begin() + i, t.begin() + i + k);
        const int at = best_j > i ? best_j - k : best_j;
        t.insert(t.begin() + at, chain.begin(), chain.end());
        lengths_[r] += best - gain;
        ++moves_;
        improved = true;
        if (timeUp()) return true;
      }
      if (timeUp()) break;
    }
    return improved;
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

  /// Moves one chain of tour a to the best position of another tour when leximax improves.
  bool relocate(int a) {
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
          return true;
        }
      }
    }
    return false;
  }

  /// Swaps one vertex of tour a with one of another tour when leximax improves.
  bool exchange(int a) {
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
  const ShortestPathSource& paths_;
  LocalSearchOptions options_;
  Clock::time_point deadline_;
  SeededRandom random_;
  std::vector<long> lengths_;
  long moves_ = 0;
};

}  // namespace

LocalSearchStats improveTours(std::vector<Path>* tours, const ShortestPathSource& paths,
                              const LocalSearchOptions& options) {
  if (tours == nullptr) throw std::invalid_argument("improveTours: no tours");
  Search search(tours, paths, options);
  return search.run();
}

}  // namespace swarm_coverage
