/// @file node_counting.h
/// Node Counting, the first online coverage algorithm of the thesis (§3.1, Algorithm 2).
#pragma once

#include <string>

#include "swarm_coverage/online/online_algorithm.h"

namespace swarm_coverage {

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

}  // namespace swarm_coverage
