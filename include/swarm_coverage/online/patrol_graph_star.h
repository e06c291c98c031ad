/// @file patrol_graph_star.h
/// PatrolGRAPH*'s online phase, the fourth online coverage algorithm of the thesis (§3.4, Algorithm 5);
/// its offline phase, the transition matrix P, is in transition_matrix.h.
#pragma once

#include <string>

#include "swarm_coverage/online/online_algorithm.h"
#include "swarm_coverage/online/transition_matrix.h"

namespace swarm_coverage {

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

}  // namespace swarm_coverage
