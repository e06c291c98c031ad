/// @file lrta.h
/// LRTA* for coverage, the second online coverage algorithm of the thesis (§3.2, Algorithm 3).
#pragma once

#include <string>

#include "swarm_coverage/online/online_algorithm.h"

namespace swarm_coverage {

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

}  // namespace swarm_coverage
