/// @file astar.h
/// The A* point-to-point search of the VRP Greedy A* planner (thesis §4.4).
#pragma once

#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {

/// A shortest walk from `from` to `to` on `graph` by A* with the Manhattan-distance heuristic.
///
/// On the 4-connected unit-cost grid the Manhattan distance never overestimates and is consistent
/// (|h(u) - h(w)| <= 1 = c(u, w) for every edge), so the first expansion of `to` is optimal and no
/// vertex needs re-expansion. Ties on f = g + h are broken by the larger g (deeper first), then by the
/// smaller vertex id; neighbours are relaxed in increasing id order, so the result is deterministic.
/// Returns {from} when from == to and an empty path when `to` is unreachable.
/// @throw std::out_of_range when `from` or `to` is not a vertex of `graph`.
Path findPathAStar(const NavigationGraph& graph, VertexId from, VertexId to);

}  // namespace swarm_coverage
