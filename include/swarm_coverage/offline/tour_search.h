/// @file tour_search.h
/// Fast local search for one robot's closed tour on a dense distance matrix: 2-opt and or-opt restricted to
/// candidate (nearest-neighbour) lists, driven by a queue of active vertices, then iterated with small random
/// segment swaps. Used per region by the partition planner (partition_planner.h), where the all-pairs moves of
/// local_search.h cost O(|R|^2) per pass and get too few passes done in the time budget (an extension of
/// thesis ch. 4, like local_search.h: the thesis's planner has no post-optimisation, §5.1.7).
#pragma once

#include <cstdint>

#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/offline/shortest_path_source.h"

namespace swarm_coverage {

/// Bounds of improveSingleTour.
struct TourSearchOptions {
  int neighbours = 10;        ///< candidate list size per vertex (nearest tour vertices by d, ties smaller id)
  int max_segment = 3;        ///< longest chain moved by or-opt [vertices]
  double time_limit_s = 0.0;  ///< wall-clock budget of the kick phase [s]; 0: descent only. The first
                              ///< descent always runs to its local optimum, whatever the budget
  long max_kicks = -1;        ///< cap on kicks (-1: until the time limit); with a cap that the budget does
                              ///< not cut short, the result depends only on the tour and the seed
  int max_kick_segment = 30;  ///< longest of the two adjacent segments a kick swaps [vertices]
  std::uint32_t seed = 1;     ///< seed of the kicks
};

/// What improveSingleTour did.
struct TourSearchStats {
  long initial_length = 0;  ///< tour length before [moves]
  long final_length = 0;    ///< tour length after [moves]
  long moves = 0;           ///< improving 2-opt / or-opt moves applied
  long kicks = 0;           ///< kicks tried
  long accepted_kicks = 0;  ///< kicks whose descent gave a tour no longer than before (kept)
};

/// Shortens one closed tour (start first and last, every entry a vertex of the graph `paths` was built on) in
/// place. Repeated visits are dropped first (never longer, by the triangle inequality), so the tour's vertex
/// set is preserved and the start stays first and last.
///
/// Descent: a queue of active vertices (all at first); for the vertex taken, the best 2-opt move creating an
/// edge to one of its candidates that is shorter than the tour edge it replaces, and the best or-opt move of a
/// chain of 1..max_segment vertices starting or ending at it to an edge next to a candidate of the chain's
/// ends (either orientation); an improving move is applied and the ends of the changed edges become active.
/// Kicks (iterated local search): two adjacent random segments of 1..max_kick_segment vertices are swapped,
/// the ends of the three changed edges are descended, and the result is kept when not longer, else undone.
/// @throw std::invalid_argument if the tour is empty or not closed, or a vertex is not in the matrix's graph
/// or not connected to the others.
TourSearchStats improveSingleTour(Path* tour, const AllPairsPaths& paths,
                                  const TourSearchOptions& options = TourSearchOptions());

}  // namespace swarm_coverage
