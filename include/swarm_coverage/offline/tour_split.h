/// @file tour_split.h
/// Route-first, cluster-second construction for robots sharing one start: one closed "giant" tour through
/// every vertex is cut into consecutive pieces, each closed through the start, so that the longest piece is as
/// short as possible (the min-max split; an extension of thesis ch. 4, whose greedy planners build the tours
/// simultaneously, §4.5, and have no post-optimisation, §5.1.7).
#pragma once

#include <vector>

#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/offline/shortest_path_source.h"

namespace swarm_coverage {

/// Cuts the closed tour `giant` (s, v_1, ..., v_n, s) into at most `count` closed tours s, v_i, ..., v_j, s of
/// consecutive vertices, minimising the longest (lengths by `paths`, in moves). The split is optimal for the
/// given order: a piece's length never shrinks when it is extended by one vertex nor grows when its first vertex
/// is dropped (triangle inequality), so for a limit L the greedy "extend while <= L" cut is feasible iff any cut
/// is, and L is found by bisection. Always returns `count` tours; unused robots get {s, s}.
/// @throw std::invalid_argument if count < 1, the tour is not closed, or two consecutive vertices (or a vertex
/// and the start) are not connected.
std::vector<Path> splitClosedTour(const Path& giant, int count, const ShortestPathSource& paths);

/// Route first, cluster second for robots at distinct starts: `cycle` (v_0, ..., v_{n-1}, v_0) is a closed tour
/// through every vertex to cover, the starts among them. Robot i gets one arc v_p .. v_{q-1} of consecutive
/// cycle vertices (cyclically) that contains its start s_i = v_t, the arcs partitioning the cycle; its tour is
/// s_i, v_{t+1} .. v_{q-1}, v_p .. v_{t-1}, s_i, of length len(v_p .. v_{q-1}) + d(v_{q-1}, v_p) (the arc
/// closed by one shortest walk). The arcs minimise the longest such tour for the given cycle: the length only
/// grows when an arc is extended at either end (triangle inequality), so for a limit L and a fixed first cut,
/// taking each arc as long as possible is feasible iff any cut is; L is found by bisection, the first cut tried
/// at every position of the shortest gap between two consecutive starts. Returns one tour per start, in the
/// order of `starts` ({s, s} for a robot whose arc is its start alone).
/// @throw std::invalid_argument if the cycle is not closed, a start is missing from it or not distinct from
/// the others, a vertex repeats, or two vertices are not connected.
std::vector<Path> splitCycleAtStarts(const Path& cycle, const std::vector<VertexId>& starts,
                                     const ShortestPathSource& paths);

/// Re-splits a plan of closed tours at distinct starts (concatenate, then split; the min-max objective of thesis
/// §4.1, eq. 4.1, minimised exactly over the cuts of one visiting order, where the greedy of §4.2 and §4.5 builds
/// the tours by insertion and never moves a vertex again): the tours, each rotated to begin
/// at its start and its repeated vertices dropped, are chained into one cycle (from tour 0, next the tour whose
/// start is nearest to the end of the chain so far, ties smaller index), and the cycle, in both directions, is cut
/// by splitCycleAtStarts. Every current tour is one arc of that cycle, so the optimal cut is never longer than
/// the longest current tour; it moves work along the whole chain of neighbouring tours at once (the boundary
/// shifts of a robot's work that one-vertex relocations from the longest tour reach only step by step).
/// Returns the result when its sorted lengths (longest first) are lexicographically smaller than the input's,
/// else the input unchanged; `changed` (optional) tells which. Cost O(n log L x g) for n vertices, L the
/// total length and g the shortest tour (splitCycleAtStarts).
/// @throw std::invalid_argument if `tours` and `starts` differ in size, the starts are not distinct, a tour is not
/// closed at its start, or two vertices are not connected.
std::vector<Path> resplitTours(const std::vector<Path>& tours, const std::vector<VertexId>& starts,
                               const ShortestPathSource& paths, bool* changed = nullptr);

}  // namespace swarm_coverage
