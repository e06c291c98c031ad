/// @file rectangle_tour.h
/// The optimal one-robot coverage walk of an obstacle-free rectangle, built directly (no search): the easy
/// case of the thesis's free-map experiments (§5.1, Fig. 5.12), answered in O(|V|).
#pragma once

#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {

/// When the vertices reachable from `start` are exactly the cells of an axis-aligned rectangle of at least
/// 2 x 2 (rows x cols) cells, sets `walk` to a closed walk from `start` visiting all of them and returns
/// true; otherwise returns false and leaves `walk` alone.
///
/// With an even side, the walk is a Hamiltonian cycle (boustrophedon rows over all columns but the first,
/// which is the way back): |V| moves. With both sides odd (no Hamiltonian cycle exists, the grid being
/// bipartite with unequal colour classes) the cycle of all rows but the last gets detours through the last
/// row: |V| + 1 moves. Either way the length meets the counting bound of closedWalkLowerBound (lower_bound.h),
/// even ceil((|V| - 1) / 1) + 1, so the walk is optimal.
/// @throw std::invalid_argument if `start` is not a vertex.
bool rectangleCoverageWalk(const NavigationGraph& graph, VertexId start, Path* walk);

}  // namespace swarm_coverage
