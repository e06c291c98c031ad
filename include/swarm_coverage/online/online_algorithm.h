/// @file online_algorithm.h
/// Real-time-search coverage (thesis ch. 3, Algorithm 1) behind one small interface, with its four choose
/// operators: Node Counting (Alg. 2), LRTA* (Alg. 3), Edge Counting (Alg. 4) and PatrolGRAPH* (Alg. 5).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/core/seeded_random.h"
#include "swarm_coverage/online/count_map.h"
#include "swarm_coverage/online/transition_matrix.h"

namespace swarm_coverage {

/// Breaks a tie between equally good next vertices (thesis ch. 3: "chooses randomly one of the equally
/// best values").
class TieBreaker {
 public:
  virtual ~TieBreaker() = default;
  /// Index in [0, n) of the chosen one of `candidates[0..n)` (listed in increasing vertex id; n >= 2).
  virtual int pick(const VertexId* candidates, int n) = 0;
};

/// Uniformly random tie-breaking from a seeded SeededRandom (same seed, same choices, on every platform).
class RandomTieBreaker : public TieBreaker {
 public:
  explicit RandomTieBreaker(std::uint64_t seed = 0) : random_(seed) {}
  int pick(const VertexId* /*candidates*/, int n) override { return static_cast<int>(random_.below(n)); }
  SeededRandom& random() { return random_; }

 private:
  SeededRandom random_;
};

/// Sizes of the fixed candidate buffers: NavigationGraph is 4-connected.
constexpr int kMaxOnlineDegree = 4;

/// The choose operator of one real-time-search coverage algorithm (thesis Algorithm 1, line 4).
///
/// An algorithm object is stateless and shared by all robots: every robot decides from ITS OWN copy of the
/// shared state (a CountMap), so copies may differ when messages are late or lost. The template method
/// decide() chooses the next vertex (hook chooseNext) and describes the resulting change of state as a
/// CountUpdate (hook describeChange); the caller applies the update to its own copy at once and publishes
/// it to the others (CoverageAgent does both). Every update also counts one visit of the chosen vertex, so
/// every robot knows when the set U of unvisited vertices is empty (Algorithm 1, line 3).
///
/// The graph passed to the constructor must outlive the algorithm.
class OnlineCoverageAlgorithm {
 public:
  /// @throw std::invalid_argument if the graph has a vertex of degree > kMaxOnlineDegree.
  explicit OnlineCoverageAlgorithm(const NavigationGraph& graph);
  virtual ~OnlineCoverageAlgorithm() = default;
  OnlineCoverageAlgorithm(const OnlineCoverageAlgorithm&) = delete;
  OnlineCoverageAlgorithm& operator=(const OnlineCoverageAlgorithm&) = delete;

  /// Short name used on the command line: "nc", "lrta", "ec", "pg".
  virtual std::string name() const = 0;
  /// The counters this algorithm's count maps must keep.
  virtual CountFields fields() const = 0;

  /// A zeroed count map with this algorithm's fields (one per robot copy).
  CountMap makeCountMap() const { return CountMap(index_, fields()); }

  /// Template method: chooses robot `robot`'s next vertex at `current` from `counts` (its own copy) and
  /// returns the update describing the change (its `robot`, `seq`, `from` = current, `to` = the choice).
  /// Returns false (and leaves `update` alone) when `current` has no neighbour.
  /// @throw std::invalid_argument if `current` is not a vertex.
  bool decide(const CountMap& counts, VertexId current, int robot, std::uint32_t seq, TieBreaker& ties,
              CountUpdate* update) const;

  /// Hints the CPU to fetch what a choice at `v` with `counts` will read (used by the simulator one round
  /// ahead; no effect on results).
  void prefetch(const CountMap& counts, VertexId v) const {
    index_->prefetch(v);
    counts.prefetch(v, graph_.map().width());
  }

  const NavigationGraph& graph() const { return graph_; }
  const EdgeIndex& edgeIndex() const { return *index_; }
  std::shared_ptr<const EdgeIndex> sharedEdgeIndex() const { return index_; }

 protected:
  /// The choice among neighbours(current) (degree >= 1), ties through `ties`.
  virtual VertexId chooseNext(const CountMap& counts, VertexId current, TieBreaker& ties) const = 0;
  /// Fills the "what changed" fields of `update` (from/to/robot/seq are already set).
  virtual void describeChange(const CountMap& counts, CountUpdate* update) const = 0;

  /// Picks, among the neighbours of `current`, one with the smallest key(neighbour index i, vertex w):
  /// candidates whose keys compare equal are tied and passed to `ties`. Key must be totally ordered.
  template <typename Key>
  VertexId argminNeighbour(VertexId current, TieBreaker& ties, Key key) const;

 private:
  const NavigationGraph& graph_;
  std::shared_ptr<const EdgeIndex> index_;
};

/// Node Counting, thesis §3.1, Algorithm 2: move to a neighbour with the smallest visit count c(w).
///
/// When the count changes: on CHOOSING. The chosen vertex's count is incremented in the very moment the
/// robot chooses it (update.visit_increment = 1 for `to`), before the robot travels, so a robot deciding
/// later already sees the target as visited (§3.2: this is why NC spreads several robots better than
/// LRTA*). Thesis ambiguity: Algorithm 2 line 2 reads c(v_c) = 1 + c(v_c), i.e. the current vertex counted
/// on leaving; appendix A.1 instead shows c(start) = 1 at t = 0 before any decision, which is our reading
/// (a vertex's count = the robots that arrived or are about to arrive there, starts included). For a single
/// robot both readings give the same count maps at arrival instants.
class NodeCounting : public OnlineCoverageAlgorithm {
 public:
  explicit NodeCounting(const NavigationGraph& graph) : OnlineCoverageAlgorithm(graph) {}
  std::string name() const override { return "nc"; }
  CountFields fields() const override { return CountFields{}; }

 protected:
  VertexId chooseNext(const CountMap& counts, VertexId current, TieBreaker& ties) const override;
  void describeChange(const CountMap& counts, CountUpdate* update) const override;
};

/// Learning Real-Time A* for coverage, thesis §3.2, Algorithm 3 (Koenig's value-update rule): move to a
/// neighbour w with the smallest c_LRTA(w) and set c_LRTA(v) = 1 + c_LRTA(w) for the current vertex v.
///
/// When the count changes: on ARRIVAL. The value updated is the one of the vertex the robot stands on, and
/// it depends on the robot's next choice, so it can only be published once the robot has reached v and
/// decides there (§3.2); the target w is not marked, so robots on the same vertex may all choose the same w.
/// (The update is published at the decision at v, which is the robot's arrival instant at v.)
/// Merge rule: c_LRTA(v) := max(c_LRTA(v), 1 + min_w c_LRTA(w)). Starting from all zeros, one robot's
/// values stay consistent (c(v) <= 1 + c(w) for all neighbours w), so the thesis's assignment never
/// decreases a value and the max is the thesis's rule; for many robots it makes merging copies
/// order-independent and idempotent. Visit counts (for U) are counted on choosing, as for NC.
class Lrta : public OnlineCoverageAlgorithm {
 public:
  explicit Lrta(const NavigationGraph& graph) : OnlineCoverageAlgorithm(graph) {}
  std::string name() const override { return "lrta"; }
  CountFields fields() const override { return CountFields{true, false, false}; }

 protected:
  VertexId chooseNext(const CountMap& counts, VertexId current, TieBreaker& ties) const override;
  void describeChange(const CountMap& counts, CountUpdate* update) const override;
};

/// Edge Counting, thesis §3.3, Algorithm 4: leave along an outgoing edge e_cl with the smallest traversal
/// count k_cl, then k_cl = k_cl + 1.
///
/// When the count changes: on CHOOSING (Algorithm 4 line 2, before the move): update.edge_increment = 1.
class EdgeCounting : public OnlineCoverageAlgorithm {
 public:
  explicit EdgeCounting(const NavigationGraph& graph) : OnlineCoverageAlgorithm(graph) {}
  std::string name() const override { return "ec"; }
  CountFields fields() const override { return CountFields{false, false, true}; }

 protected:
  VertexId chooseNext(const CountMap& counts, VertexId current, TieBreaker& ties) const override;
  void describeChange(const CountMap& counts, CountUpdate* update) const override;
};

/// PatrolGRAPH*'s online phase, thesis §3.4.2, Algorithm 5: with c(v) the number of departures decided at
/// the current vertex v (this one included, line 1) and k_vj the edge counts, leave along the edge with the
/// smallest Delta p_vj = k_vj / c(v) - p_vj, then k_vl += 1. The noise eta_j of Algorithm 5 is zero, as in
/// the thesis; exact ties of Delta p are broken at random. The "/v_c" of the extracted line 3 is read as
/// "/c(v_c)", the only reading that makes k/c a relative frequency.
///
/// When the counts change: on CHOOSING (lines 1 and 6): departure_increment = 1 for v, edge_increment = 1.
/// P comes from the offline phase (optimizeTransitionMatrix) or is uniform, eq. 3.3. Note: with the uniform
/// P all p_vj of a vertex are equal and c(v) is common to its edges, so argmin Delta p = argmin k_vj and the
/// algorithm makes exactly Edge Counting's choices; only the offline phase makes PatrolGRAPH* different.
class PatrolGraphStar : public OnlineCoverageAlgorithm {
 public:
  /// Uses the uniform transition matrix of eq. 3.3.
  explicit PatrolGraphStar(const NavigationGraph& graph);
  /// Uses `p`. @throw std::invalid_argument if p is not a transition matrix of `graph`.
  PatrolGraphStar(const NavigationGraph& graph, TransitionMatrix p);
  std::string name() const override { return "pg"; }
  CountFields fields() const override { return CountFields{false, true, true}; }
  const TransitionMatrix& transitionMatrix() const { return p_; }

 protected:
  VertexId chooseNext(const CountMap& counts, VertexId current, TieBreaker& ties) const override;
  void describeChange(const CountMap& counts, CountUpdate* update) const override;

 private:
  TransitionMatrix p_;
};

/// The algorithm named `name` ("nc", "lrta", "ec", "pg"; PatrolGRAPH* with uniform P).
/// @throw std::invalid_argument for an unknown name.
std::unique_ptr<OnlineCoverageAlgorithm> makeOnlineAlgorithm(const std::string& name, const NavigationGraph& graph);

/// The names makeOnlineAlgorithm accepts.
std::vector<std::string> onlineAlgorithmNames();

/// One robot's side of the online protocol: its id, its message counter, its tie-breaking stream, its own
/// copy of the counts and its duplicate filter. This is what a ROS node wraps: call chooseNext() when the
/// robot has reached a vertex and publish the returned update; call receive() for every message from the
/// topic (its own echo is recognised as a duplicate, since chooseNext already applied it).
class CoverageAgent {
 public:
  /// @param algorithm shared choose operator (must outlive the agent)
  /// @param robot this robot's id in 0..robot_count-1; @param seed tie-breaking seed (see robotSeed)
  /// @throw std::invalid_argument if robot is outside 0..robot_count-1.
  CoverageAgent(const OnlineCoverageAlgorithm& algorithm, int robot, int robot_count, std::uint64_t seed);

  /// Clears the counts, the filter, the message counter and restarts the tie-breaking stream of the seed, then
  /// counts the robots' starts (all robots know all starts, as the launch gives them).
  void reset(const std::vector<VertexId>& starts);
  /// Decides at `current` with the own copy, applies the update to the own copy and returns it in `update`
  /// for publishing. False when `current` has no neighbour.
  bool chooseNext(VertexId current, CountUpdate* update);
  /// Applies a received message unless it is a duplicate (or older than the filter's window).
  /// Returns whether it was applied.
  bool receive(const CountUpdate& update);

  int robot() const { return robot_; }
  const CountMap& counts() const { return counts_; }
  /// True when the own copy has every vertex of the graph visited at least `min_visits` times.
  bool believesCoverageComplete(int min_visits) const;

 private:
  const OnlineCoverageAlgorithm& algorithm_;
  int robot_;
  std::uint32_t next_seq_ = 1;
  std::uint64_t seed_;
  RandomTieBreaker ties_;
  CountMap counts_;
  UpdateFilter filter_;
};

// ---- template implementation ----

template <typename Key>
VertexId OnlineCoverageAlgorithm::argminNeighbour(VertexId current, TieBreaker& ties, Key key) const {
  const VertexId* nbrs = index_->slots(current);  // decide() checked current and that nbrs[0] >= 0
  std::array<VertexId, kMaxOnlineDegree> tied;
  int n = 1;
  tied[0] = nbrs[0];
  auto best = key(0, nbrs[0]);
  for (int i = 1; i < kMaxOnlineDegree && nbrs[i] >= 0; ++i) {
    const auto k = key(i, nbrs[i]);
    if (k < best) {
      best = k;
      n = 0;
      tied[n++] = nbrs[i];
    } else if (!(best < k)) {
      tied[n++] = nbrs[i];
    }
  }
  return n == 1 ? tied[0] : tied[ties.pick(tied.data(), n)];
}

}  // namespace swarm_coverage
