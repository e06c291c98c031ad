/// @file walk_splice.h
/// Joining closed walks over neighbouring cells into one closed walk at almost no cost: where two walks run
/// side by side (a move a -> a' of one next to a move b -> b' of the other, a beside b and a' beside b'),
/// dropping both moves and stepping across twice merges the two cycles with no extra move. This is how the
/// partition planner joins the pieces of a region too large for one distance matrix (partition_planner.h), an
/// extension of the tour construction of thesis ch. 4.
#pragma once

#include <vector>

#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {

/// Splices the closed walk `piece` into the closed walk `*walk` (both start and end at the same vertex; {v}
/// counts as closed; the two share no vertex). Prefers a splice across two parallel moves, which adds exactly
/// pathLength(piece) moves; otherwise enters `piece` from a neighbouring cell and comes back, which adds
/// pathLength(piece) + 2. `*walk` keeps its first and last vertex.
/// @return the moves added beyond pathLength(piece) (0 or 2), or -1 (and `*walk` unchanged) when no vertex of
/// `piece` is a grid neighbour of a vertex of `*walk`.
long spliceClosedWalk(const NavigationGraph& graph, const Path& piece, Path* walk);

/// Joins `pieces` (closed walks over pairwise disjoint vertex sets) into `*walk`, one at a time, each time the
/// first piece (in order) that splices at no extra cost, else the first that splices at all.
/// @return the extra moves of all splices, or -1 when some piece touches neither `*walk` nor the pieces joined
/// so far (then `*walk` holds the pieces that could be joined).
long joinClosedWalks(const NavigationGraph& graph, const std::vector<Path>& pieces, Path* walk);

}  // namespace swarm_coverage
