/// @file local_search.h
/// Local search on the min-max objective (thesis eq. 4.1) after a greedy construction: the heuristic
/// post-optimisation the thesis does without (§5.1.7).
#pragma once

#include <cstdint>
#include <vector>

#include "swarm_coverage/core/deadline.h"
#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/offline/shortest_path_source.h"

namespace swarm_coverage {

/// Bounds of the local search.
struct LocalSearchOptions {
  double time_limit_s = 1.0;  ///< wall-clock budget [s]; the search stops at the first check after it
  int max_segment = 3;        ///< longest chain moved by or-opt and relocate [vertices]
  bool perturb = true;        ///< after convergence, ruin-and-recreate around the longest tour until the budget ends
  int max_rounds = -1;        ///< cap on perturbation rounds (-1: until the time limit); with a cap and a
                              ///< budget that is not reached, the result depends only on the seed
  long target_max = 0;        ///< stop perturbing once the longest tour is <= this (e.g. a lower bound); 0: never
  std::uint32_t seed = 1;     ///< seed of the perturbation
};

/// What the search did.
struct LocalSearchStats {
  long initial_max = 0;    ///< longest tour before [moves]
  long final_max = 0;      ///< longest tour after [moves]
  long moves = 0;          ///< improving moves applied
  int rounds = 0;          ///< perturbation rounds tried
  bool converged = false;  ///< the descent reached a local optimum before the time limit
};

/// Improves closed tours in place. Each tour is a sequence of vertices to visit (start first and last, as
/// OfflinePlan::tours of the Floyd–Warshall planners), its length the sum of d over consecutive vertices; the
/// set of tour vertices is preserved, so coverage after expandTour() is preserved.
///
/// Moves: intra-tour 2-opt (segment reversal) and or-opt (a chain of 1..max_segment vertices moved, possibly
/// reversed), both by the candidate-list descent of improveSingleTour (tour_search.h) on each tour that changed;
/// inter-tour relocate (a chain moved to the best position of another tour) and exchange (two
/// vertices swapped between tours), tried from the longest tour first and only out of the three longest (ties
/// included). A move is applied only when it improves
/// the sorted vector of tour lengths lexicographically from the largest (leximax): the longest tour never
/// grows and the total never grows while the longest stays. With `perturb`, at a local optimum a region of
/// the longest tours is removed and reinserted by cheapest min-max insertion, descended again and kept only
/// when leximax-better than the best so far; the best tours are returned.
/// @throw std::invalid_argument if a tour is empty or not closed, or two of its vertices are not connected.
LocalSearchStats improveTours(std::vector<Path>* tours, const AllPairsPaths& paths,
                              const LocalSearchOptions& options = LocalSearchOptions());

/// Length of a closed tour by the matrix's unchecked dense lookup [moves]; its vertices must be vertices of the
/// matrix's graph, connected to each other (as in every tour the searches below build).
long denseTourLength(const Path& tour, const AllPairsPaths& paths);

/// `tour` with `v` inserted where it adds the least length (between two consecutive entries; the first such place).
/// Same preconditions as denseTourLength.
Path withCheapestInsertion(const Path& tour, VertexId v, const AllPairsPaths& paths);

/// Re-solved transfers from the longest tour (issue 15): one cell v of the longest tour (not its start), or two
/// consecutive entries v, w of it that are grid neighbours, next to a vertex of another tour j, move to j (each at
/// j's cheapest insertion position), and both changed tours are re-solved by improveSingleTour (its descent, then
/// `kicks_per_entry` kicks per tour entry, capped by count, so deterministic); the transfer is kept when the sorted
/// tour lengths get leximax-shorter, and the scan starts again from the new longest tour. Unlike the relocate of
/// improveTours, which prices a move by its insertion and removal costs only, this measures the re-solved lengths:
/// on a grid a closed walk often gets shorter only when two cells leave it, or when it takes another shape.
/// At most `max_trials` re-solves (a work cap: the result depends only on the tours and the caps); `deadline` is
/// checked between trials only, so a cut run is a prefix of the uncut one, and each transfer only shortens.
/// Returns the number of transfers applied.
/// @throw std::invalid_argument if a tour is not closed.
int transferFromLongest(std::vector<Path>* tours, const AllPairsPaths& paths, long max_trials, const Deadline& deadline,
                        long kicks_per_entry = 0);

/// Re-split chains from the longest tour (issue 15), an ejection chain over neighbouring tours. Tour a, the longest,
/// of length L, gives a block of its cells (not its start) to a tour j next to it (a cell of j is a grid neighbour of
/// a cell of a): the first delta = 1, 2, 3, 4, 6, 9, 13, ... (at most half of a's cells past 4) of its cells, ranked
/// by grid steps inside a from the boundary with j (peeled), or by d(s_j, v) - d(s_a, v) (a bisector), ties farther
/// from s_a first. Both tours keep the order of their old cells, the new ones inserted where they add least, and are
/// re-solved like transferFromLongest's. Per ranking, the first delta that brings a below L is taken; when j is then
/// at or above L, j is unloaded the same way into a tour next to it and off the chain (at most `max_depth` splits;
/// partners shortest first). A chain is applied when every tour on it ends below L (so the sorted lengths get
/// leximax-shorter), and the scan starts again from the new longest tour; when no chain starts from one longest tour,
/// the next one of the same length is tried. It passes work along a path of regions
/// where no single two-tour move shortens the longest tour. At most `max_trials` re-solves (a work cap: the result
/// depends only on the tours and the caps); `deadline` is checked between trials only, so a cut run is a prefix of
/// the uncut one. Returns the chains applied.
/// @throw std::invalid_argument if a tour is not closed.
int resplitChainsFromLongest(std::vector<Path>* tours, const AllPairsPaths& paths, long max_trials,
                             const Deadline& deadline, long kicks_per_entry = 0, int max_depth = 1);

}  // namespace swarm_coverage
