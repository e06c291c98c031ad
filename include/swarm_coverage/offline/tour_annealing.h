/// @file tour_annealing.h
/// Simulated annealing of the division of cells between closed tours, toward a shorter longest tour (issue 15):
/// the moves of local_search.h are kept only when the sorted tour lengths get leximax-shorter, so they stop where
/// every single move first needs a sideways one. This search accepts sideways and, at a temperature, worse moves
/// between tours, under a hard cap at the longest tour of the best plan (an extension of thesis ch. 4, like
/// local_search.h: the thesis's planner has no post-optimisation, §5.1.7).
#pragma once

#include <cstdint>
#include <vector>

#include "swarm_coverage/core/deadline.h"
#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/offline/shortest_path_source.h"

namespace swarm_coverage {

/// Bounds of annealTours.
struct TourAnnealingOptions {
  long max_proposals = 0;            ///< proposed moves in all (a work cap; the result depends only on the tours, the
                                     ///< seed and the caps when `deadline` does not cut it short)
  long proposals_per_cycle = 20000;  ///< one cooling from start_temperature to end_temperature; each cycle after the
                                     ///< first starts again from the best plan
  double start_temperature = 3.0;    ///< [score units: moves]
  double end_temperature = 0.3;      ///< [score units: moves]
  long target = 0;                   ///< stop once the longest tour is <= this (e.g. the lower bound); 0: never
  std::uint32_t seed = 1;            ///< seed of the proposals
};

/// What annealTours did.
struct TourAnnealingStats {
  long initial_max = 0;  ///< longest tour before [moves]
  long final_max = 0;    ///< longest tour after [moves]
  long proposals = 0;    ///< moves proposed
  long accepted = 0;     ///< moves accepted
  long new_longest = 0;  ///< times the best plan's longest tour got shorter
};

/// Improves closed tours (start first and last, as OfflinePlan::tours) in place by simulated annealing of which
/// tour visits which cell; *tours is replaced only by a plan whose sorted lengths are leximax-shorter.
///
/// First every tour lists the cells of its expanded walk (expandTour) that no earlier tour lists (each cell then
/// belongs to one tour; dropping a visit never lengthens a closed tour, by the triangle inequality), so coverage
/// is kept by every later move. A proposal takes a tour a (most often one above the target T = M - 2, M the
/// longest tour of the best plan), one of its cells v that is no start (and sometimes a grid neighbour of v in a
/// too) and a tour b owning a grid neighbour of v; v leaves a, is inserted where it adds least into b, and both
/// tours are descended by improveSingleTour (tour_search.h). The score is
/// 4 sum_i max(0, l_i - T) + sum_i l_i [moves]; a proposal that puts a tour above M is refused, one that does not
/// raise the score is accepted, and a worse one with probability exp(-delta / temperature). When every tour is
/// <= T the plan is the new best and T drops by 2 (tours on a grid have even length).
/// `deadline` is checked every 64 proposals only, so a cut run is a prefix of the uncut one.
/// @throw std::invalid_argument if a tour is empty or not closed, or two of its vertices are not connected.
TourAnnealingStats annealTours(std::vector<Path>* tours, const AllPairsPaths& paths,
                               const TourAnnealingOptions& options, const Deadline& deadline = Deadline::never());

}  // namespace swarm_coverage
