#include "swarm_coverage/offline/tour_search.h"

#include <algorithm>
#include <deque>
#include <stdexcept>
#include <utility>
#include <vector>

#include "swarm_coverage/core/deadline.h"
#include "swarm_coverage/core/seeded_random.h"

namespace swarm_coverage {
namespace {

/// The search state: the tour as a cycle of local ids (0..m-1, in order of first visit), the start at
/// position 0 (no move shifts position 0: every changed range starts at position 1 or later).
class TourSearch {
 public:
  TourSearch(const Path& tour, const AllPairsPaths& paths, const TourSearchOptions& options)
      : paths_(paths), options_(options), random_(options.seed) {
    if (tour.empty() || tour.front() != tour.back()) {
      throw std::invalid_argument("improveSingleTour: the tour is not closed");
    }
    const NavigationGraph& graph = paths.graph();
    std::vector<int> local(graph.vertexCount(), -1);
    for (VertexId v : tour) {
      const int dense = graph.denseIndex(v);
      if (dense < 0) throw std::invalid_argument("improveSingleTour: a tour entry is not a vertex of the matrix");
      if (local[dense] >= 0) continue;
      local[dense] = static_cast<int>(id_.size());
      id_.push_back(v);
      dense_.push_back(dense);
    }
    m_ = static_cast<int>(id_.size());
    for (int a = 0; a < m_; ++a) {
      if (d(0, a) < 0) throw std::invalid_argument("improveSingleTour: two tour vertices are not connected");
      order_.push_back(a);
      pos_.push_back(a);
    }
    length_ = cycleLength();
  }

  TourSearchStats run() {
    TourSearchStats stats;
    stats.initial_length = length_;
    if (m_ >= 4) {
      buildCandidates();
      queued_.assign(m_, 1);
      for (int a = 0; a < m_; ++a) queue_.push_back(a);
      descend();
      kick(&stats);
    }
    stats.final_length = length_;
    stats.moves = moves_;
    return stats;
  }

  Path tour() const {
    Path result;
    for (int a : order_) result.push_back(id_[a]);
    result.push_back(id_[order_[0]]);
    return result;
  }

 private:
  long d(int a, int b) const { return paths_.denseDistance(dense_[a], dense_[b]); }
  int succ(int p) const { return p + 1 == m_ ? 0 : p + 1; }
  int pred(int p) const { return p == 0 ? m_ - 1 : p - 1; }
  int at(int p) const { return order_[p]; }

  long cycleLength() const {
    long length = 0;
    for (int p = 0; p < m_; ++p) length += d(at(p), at(succ(p)));
    return length;
  }

  /// The options_.neighbours nearest other tour vertices of each vertex, nearest first (ties: smaller id), by
  /// a breadth-first search on the matrix's graph that stops after the depth where enough were found.
  void buildCandidates() {
    const NavigationGraph& graph = paths_.graph();
    k_ = std::min(options_.neighbours, m_ - 1);
    candidates_.assign(static_cast<std::size_t>(m_) * k_, 0);
    std::vector<int> local(graph.vertexCount(), -1);
    for (int a = 0; a < m_; ++a) local[dense_[a]] = a;
    std::vector<int> seen(graph.vertexCount(), -1);
    std::vector<VertexId> frontier;
    std::vector<VertexId> next;
    std::vector<std::pair<int, int>> found;  // (distance, local id)
    for (int a = 0; a < m_; ++a) {
      found.clear();
      frontier.assign(1, id_[a]);
      seen[dense_[a]] = a;
      for (int depth = 1; !frontier.empty() && static_cast<int>(found.size()) < k_; ++depth) {
        next.clear();
        for (VertexId u : frontier) {
          for (VertexId w : graph.neighbours(u)) {
            const int dw = graph.denseIndex(w);
            if (seen[dw] == a) continue;
            seen[dw] = a;
            next.push_back(w);
            if (local[dw] >= 0) found.emplace_back(depth, local[dw]);
          }
        }
        frontier.swap(next);
      }
      std::sort(found.begin(), found.end(), [this](const std::pair<int, int>& x, const std::pair<int, int>& y) {
        return x.first != y.first ? x.first < y.first : id_[x.second] < id_[y.second];
      });
      for (int k = 0; k < k_; ++k) candidates_[static_cast<std::size_t>(a) * k_ + k] = found[k].second;
    }
  }

  void activate(int a) {
    if (!queued_[a]) {
      queued_[a] = 1;
      queue_.push_back(a);
    }
  }

  void refreshPositions(int from, int to) {
    for (int p = from; p <= to; ++p) pos_[at(p)] = p;
    dirty_from_ = std::min(dirty_from_, from);
    dirty_to_ = std::max(dirty_to_, to);
  }

  /// Replaces edges (p_i, p_i+1) and (p_j, p_j+1) by (p_i, p_j) and (p_i+1, p_j+1).
  void applyTwoOpt(int i, int j, long delta) {
    const int lo = std::min(i, j);
    const int hi = std::max(i, j);
    activate(at(lo));
    activate(at(lo + 1));
    activate(at(hi));
    activate(at(succ(hi)));
    std::reverse(order_.begin() + lo + 1, order_.begin() + hi + 1);
    refreshPositions(lo + 1, hi);
    length_ += delta;
    ++moves_;
  }

  /// Moves the chain at positions s..s+k-1 between the ends of edge (p_e, p_e+1), reversed or not.
  void applyOrOpt(int s, int k, int e, bool reversed, long delta) {
    activate(at(s - 1));
    activate(at(s));
    activate(at(s + k - 1));
    activate(at(succ(s + k - 1)));
    activate(at(e));
    activate(at(succ(e)));
    std::vector<int> chain(order_.begin() + s, order_.begin() + s + k);
    if (reversed) std::reverse(chain.begin(), chain.end());
    order_.erase(order_.begin() + s, order_.begin() + s + k);
    const int after = e > s ? e - k : e;  // position of the edge's first end once the chain is out
    order_.insert(order_.begin() + after + 1, chain.begin(), chain.end());
    refreshPositions(std::min(s, after + 1), std::max(s + k - 1, e));
    length_ += delta;
    ++moves_;
  }

  /// The best improving 2-opt or or-opt move around vertex a, applied; false when there is none.
  bool improveAt(int a) {
    long best = 0;
    int kind = 0;  // 1: 2-opt, 2: or-opt
    int bi = 0, bj = 0, bk = 0;
    bool brev = false;
    const int i = pos_[a];
    const int* cand = &candidates_[static_cast<std::size_t>(a) * k_];
    for (int side = 0; side < 2; ++side) {
      const int ip = side == 0 ? i : pred(i);  // the edge (ip, ip+1) that a loses
      const int b = side == 0 ? at(succ(i)) : at(pred(i));
      const long dab = d(a, b);
      for (int q = 0; q < k_; ++q) {
        const int c = cand[q];
        const long dac = d(a, c);
        if (dac >= dab) break;
        const int j = pos_[c];
        const int jp = side == 0 ? j : pred(j);
        const int cn = side == 0 ? at(succ(j)) : at(pred(j));
        if (c == b || cn == a) continue;
        const long delta = dac + d(b, cn) - dab - d(c, cn);
        if (delta < best) {
          best = delta;
          kind = 1;
          bi = ip;
          bj = jp;
        }
      }
    }
    for (int k = 1; k <= options_.max_segment && m_ - k >= 3; ++k) {
      for (int end = 0; end < (k == 1 ? 1 : 2); ++end) {
        const int s = end == 0 ? i : i - k + 1;  // a first, then a last
        if (s < 1 || s + k - 1 > m_ - 1) continue;
        const int f = at(s);
        const int l = at(s + k - 1);
        const int p = at(s - 1);
        const int nx = at(succ(s + k - 1));
        const long gain = d(p, f) + d(l, nx) - d(p, nx);
        if (gain <= best) continue;
        for (int which = 0; which < 2; ++which) {
          const int e_end = which == 0 ? f : l;
          const int* ce = &candidates_[static_cast<std::size_t>(e_end) * k_];
          for (int q = 0; q < k_; ++q) {
            const int c = ce[q];
            if (d(e_end, c) >= gain) break;
            const int jc = pos_[c];
            if (jc >= s && jc <= s + k - 1) continue;
            for (int e : {pred(jc), jc}) {
              if (e >= s - 1 && e <= s + k - 1) continue;  // an edge touching the chain
              const int x = at(e);
              const int y = at(succ(e));
              const long base = d(x, y);
              const long forward = d(x, f) + d(l, y) - base - gain;
              const long backward = d(x, l) + d(f, y) - base - gain;
              if (forward < best) {
                best = forward;
                kind = 2;
                bi = s;
                bk = k;
                bj = e;
                brev = false;
              }
              if (backward < best) {
                best = backward;
                kind = 2;
                bi = s;
                bk = k;
                bj = e;
                brev = true;
              }
            }
          }
        }
      }
    }
    if (kind == 1) applyTwoOpt(bi, bj, best);
    if (kind == 2) applyOrOpt(bi, bk, bj, brev, best);
    return kind != 0;
  }

  void descend() {
    while (!queue_.empty()) {
      const int a = queue_.front();
      queue_.pop_front();
      queued_[a] = 0;
      if (improveAt(a)) activate(a);
    }
  }

  /// Iterated local search: swap two adjacent random segments, descend, keep when not longer (else undo the
  /// positions the kick and its descent changed).
  void kick(TourSearchStats* stats) {
    if (options_.time_limit_s <= 0.0 || options_.max_kicks == 0 || m_ < 6) return;
    const Deadline deadline = Deadline::after(options_.time_limit_s);
    std::vector<int> kept_order = order_;
    long kept_length = length_;
    const int longest = std::max(1, std::min(options_.max_kick_segment, (m_ - 1) / 2));
    while ((options_.max_kicks < 0 || stats->kicks < options_.max_kicks) && !deadline.passed()) {
      ++stats->kicks;
      dirty_from_ = m_;
      dirty_to_ = -1;
      const int l1 = 1 + static_cast<int>(random_.below(longest));
      const int l2 = 1 + static_cast<int>(random_.below(longest));
      const int s = 1 + static_cast<int>(random_.below(m_ - l1 - l2));  // s .. s+l1+l2-1 within 1..m-1
      const int p = at(s - 1);
      const int a0 = at(s);
      const int a1 = at(s + l1 - 1);
      const int b0 = at(s + l1);
      const int b1 = at(s + l1 + l2 - 1);
      const int nx = at(succ(s + l1 + l2 - 1));
      length_ += d(p, b0) + d(b1, a0) + d(a1, nx) - d(p, a0) - d(a1, b0) - d(b1, nx);
      std::rotate(order_.begin() + s, order_.begin() + s + l1, order_.begin() + s + l1 + l2);
      refreshPositions(s, s + l1 + l2 - 1);
      for (int v : {p, a0, a1, b0, b1, nx}) activate(v);
      descend();
      if (length_ <= kept_length) {
        ++stats->accepted_kicks;
        std::copy(order_.begin() + dirty_from_, order_.begin() + dirty_to_ + 1, kept_order.begin() + dirty_from_);
        kept_length = length_;
      } else {
        std::copy(kept_order.begin() + dirty_from_, kept_order.begin() + dirty_to_ + 1, order_.begin() + dirty_from_);
        for (int q = dirty_from_; q <= dirty_to_; ++q) pos_[at(q)] = q;
        length_ = kept_length;
      }
    }
  }

  const AllPairsPaths& paths_;
  TourSearchOptions options_;
  SeededRandom random_;
  std::vector<VertexId> id_;     // local id -> vertex id
  std::vector<int> dense_;       // local id -> dense index of the matrix
  std::vector<int> order_;       // the cycle of local ids, order_[0] = the start
  std::vector<int> pos_;         // local id -> position in order_
  std::vector<int> candidates_;  // k_ nearest per local id
  int k_ = 0;
  int m_ = 0;
  std::deque<int> queue_;
  std::vector<char> queued_;
  long length_ = 0;
  long moves_ = 0;
  int dirty_from_ = 0;  // positions changed since the last kick began
  int dirty_to_ = -1;
};

}  // namespace

TourSearchStats improveSingleTour(Path* tour, const AllPairsPaths& paths, const TourSearchOptions& options) {
  if (tour == nullptr) throw std::invalid_argument("improveSingleTour: no tour");
  TourSearch search(*tour, paths, options);
  const TourSearchStats stats = search.run();
  *tour = search.tour();
  return stats;
}

}  // namespace swarm_coverage
