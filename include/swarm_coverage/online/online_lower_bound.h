/// @file online_lower_bound.h
/// A proven lower bound on the longest path of an online coverage run (open walks: robots need not return).
#pragma once

#include <string>
#include <vector>

#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {

/// Which bound onlineLowerBound computes (the "lower_bound_kind" of the result JSON).
extern const char* const kOnlineLowerBoundKind;

/// Lower bound on max_i l_i for N open walks from `starts` that together visit every vertex of `graph`
/// at least `min_visits` = c times (eq. 5.1), where a start counts as a visit:
///   max( ceil((c |V| - N) / N), max_v min_i d(s_i, v) ).
/// Proof: a walk of l moves makes l + 1 visits, so N (max l + 1) >= sum (l_i + 1) >= c |V|; and the vertex
/// farthest from every start is reached by some robot i only after d(s_i, v) moves. Vertices not reachable
/// from any start are ignored by the second term (block them first, see blockUnreachable).
/// @throw std::invalid_argument for no starts, a start that is not a vertex, or min_visits < 1.
int onlineLowerBound(const NavigationGraph& graph, const std::vector<VertexId>& starts, int min_visits);

}  // namespace swarm_coverage
