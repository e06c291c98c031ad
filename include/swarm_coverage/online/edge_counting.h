/// @file edge_counting.h
/// Edge Counting, the third online coverage algorithm of the thesis (§3.3, Algorithm 4).
#pragma once

#include <string>

#include "swarm_coverage/online/online_algorithm.h"

namespace swarm_coverage {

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

}  // namespace swarm_coverage
