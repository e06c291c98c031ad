/// @file online_algorithm.h
/// The interface of real-time-search coverage (thesis ch. 3, Algorithm 1): one choose operator per algorithm,
/// behind a template method. The four operators have a file each: node_counting.h (§3.1, Alg. 2), lrta.h
/// (§3.2, Alg. 3), edge_counting.h (§3.3, Alg. 4), patrol_graph_star.h (§3.4, Alg. 5); online_algorithm_factory.h
/// picks one by name and coverage_agent.h is one robot's side of the protocol.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/online/count_map.h"
#include "swarm_coverage/online/tie_breaker.h"

namespace swarm_coverage {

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
