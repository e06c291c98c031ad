/// @file partition_planner.h
/// Partition-first planning for large maps (~50k free cells, tens of robots) without all-pairs matrices:
/// balanced connected regions grown from the starts, one closed tour per region (an extension of thesis ch. 4).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/offline/local_search.h"
#include "swarm_coverage/offline/offline_plan.h"

namespace swarm_coverage {

/// Grows one connected region per robot from the starts, breadth-first, always extending the region with the
/// smallest size / weight (ties: smaller robot index), until every vertex reachable from a start is claimed.
/// Robots sharing a start share that vertex: it is listed in each of their regions. Region i is connected and
/// contains starts[i]. Returns the vertices of each region (increasing id order).
/// @throw std::invalid_argument if there are no starts, a start is not a vertex, or the weights are not one
/// positive value per start.
std::vector<std::vector<VertexId>> growBalancedRegions(const NavigationGraph& graph,
                                                       const std::vector<VertexId>& starts,
                                                       const std::vector<double>& weights);

/// `count` well-spread start vertices by farthest-point sampling: the first vertex of the largest
/// connected component (smallest id), then repeatedly the vertex farthest (BFS)
/// from those chosen, ties to the smaller id. Only vertices reachable from the first one are considered.
/// @throw std::invalid_argument if count < 1 or the graph has no vertex.
/// With `first` >= 0 the sampling starts there instead (then only vertices reachable from `first` count).
/// @throw std::invalid_argument also if `first` >= 0 is not a vertex.
std::vector<VertexId> farthestPointStarts(const NavigationGraph& graph, int count, VertexId first = -1);

/// The cells a region's tour may pass through: the region itself (in the given order), then the cells around it,
/// breadth-first out of the region layer by layer, up to `max_layers` layers and min(|region|, `max_margin`)
/// cells beyond the region (a partial last layer in BFS order), never more than kMaxRegionMatrixVertices in
/// all. The tour still visits only its own cells; through the margin a region holding three streets round a
/// block closes its loop along the fourth instead of walking back, and a ragged border costs fewer moves.
std::vector<VertexId> regionWithMargin(const NavigationGraph& graph, const std::vector<VertexId>& region,
                                       int max_layers, std::size_t max_margin);

/// Largest region planned with one dense distance matrix (2 bytes per pair: 32 MB).
constexpr int kMaxRegionMatrixVertices = 4000;

/// What planPartitioned did (filled when PartitionOptions::stats is given: tests and benchmarks).
struct PartitionStats {
  int cycles = 0;          ///< anytime cycles completed
  int bound = 0;           ///< the lower bound the stop rule compared with [moves]
  long first_longest = 0;  ///< longest tour after the first construction [moves]
  int chains_tried = 0;    ///< ejection chains whose tours were re-solved
  int chains_kept = 0;     ///< of them, kept (the plan got leximax-shorter)
};

/// Options of planPartitioned.
struct PartitionOptions {
  double time_limit_s = 30.0;       ///< overall budget [s] (regions, tours and their local search)
  int balance_iterations = 24;      ///< regrowths with weights corrected towards equal region sizes
  std::uint32_t seed = 1;           ///< seed of the per-region local search
  long kicks_per_vertex = 1;        ///< kicks of each region's first tour per region vertex (tour_search.h)
  bool rebalance_by_length = true;  ///< rebalance (up to 3 rounds) by the tours' measured lengths per cell
  int threads = 0;                  ///< threads planning the first tours (0: std::thread::hardware_concurrency())
  bool work_only = false;           ///< phases limited by work only (kicks, moves, rounds, stall counts), not by
                                    ///< shares of the budget, and monotone in the budget (see planPartitioned)
  int max_cycles = -1;              ///< cap on the anytime cycles after the first phases (-1: none)
  int lower_bound = 0;              ///< the plan's lower bound for the stop rule [moves] (e.g. closedWalkLowerBound's
                                    ///< value; 0: the counting bound, computed here)
  PartitionStats* stats = nullptr;  ///< filled at the end when given
};

/// Partition-first planner: grows regions (growBalancedRegions), regrowing `balance_iterations` times with
/// the weights corrected towards equal sizes and keeping the most even partition; then moves boundary cells
/// from the largest regions to smaller neighbours while both stay connected (regions sealed in by others
/// cannot be fixed by growth alone). Each region's tour is planned on the subgraph induced by the region and its
/// margin (regionWithMargin: up to 300 cells around it that its walk may cross), with the BFS distances of that
/// subgraph only (O(sum |R_i|^2) memory instead of |V|^2): a depth-first preorder tour of the region's own cells
/// improved by improveSingleTour (tour_search.h) with `kicks_per_vertex` x |R_i| kicks, so that these first
/// tours do not depend on the machine's speed unless the budget runs out first (each region may use an
/// equal share of what is left); `threads` regions at a time. With `rebalance_by_length`, the boundary moves run again
/// with each region's load = its tour's length per cell x its cells (dead ends and ragged borders cost extra moves),
/// the regions that changed get new first tours, and the new partition is kept only if its longest tour is shorter;
/// up to 3 rounds, each only if the previous round's duration still fits before 95 % of the budget; a dropped round
/// halves the next round's cap on moved cells (|V| / 10, down to |V| / 640, then |V| / 10 again). Boundary moves
/// are applied in batches (one scan of the most loaded region per batch), each round of them for at most 15 % of
/// the budget. The rest of the budget goes in anytime cycles. A cycle (1) continues whichever tour is longest in
/// slices of 4 x 2^e kicks per vertex (the min-max objective: only the longest tour counts) until 4 slices in a row did
/// not shorten it; (2) runs ejection chains: from the longest tours, cells pass along a path of neighbouring regions
/// (region adjacency graph, breadth-first, at most 6 hops) to a region with a shorter tour, each region giving the
/// cells nearest to the next one (where that cuts off too much of it, one simple point at a time instead), so that the
/// intermediate regions keep their size while the work moves to the short end; the tours of the path's regions are
/// re-solved (the old tour without the cells that left, the new ones at their cheapest insertion, then 3 kicks per
/// vertex) and the chain is kept when the sorted tour lengths get leximax-shorter (this passes work across the narrow
/// passages that two-region boundary moves cannot); (3) one round of boundary moves by measured lengths, whose changed
/// regions' tours are re-solved from their old ones like a chain's (regions up to kMaxRegionMatrixVertices cells). A
/// cycle that does not shorten the longest tour escalates the next one (level e = 0..3, then 0 again, with new seeds:
/// more kicks, more chain targets). The cycles stop when the budget ends, the plan meets its lower bound
/// (`lower_bound`, else the counting bound; with one robot, when its tour meets its region's bound, |R| rounded up to
/// even), or, once within 1.05 of the lower bound, after 3 cycles in a row that did not shorten the longest tour; far
/// from the bound they go on while the budget lasts (with neither a budget nor a cycle cap, they stop after 12 such
/// cycles). A region larger than kMaxRegionMatrixVertices is split the same way into sub-regions seeded at its start
/// and at farthest points; the sub-regions' closed tours are spliced into the start's one where two of them run side by
/// side (joinClosedWalks, walk_splice.h: no extra move, or 2 where they only touch). Vertices no start reaches are
/// left out (status kStuck, `unvisited` counts them).
///
/// With `work_only` (the default planner's setting in planCoverage) the same phases run as one fixed sequence of
/// steps whose work is counted (kicks, moves, rounds, stall counts), never timed, so that a larger budget never
/// gives a longer plan: the first construction (growth, moves by size, first tours) runs whatever the budget and is
/// never cut (a plan is always returned; it took 0.25-1.9 s on the 15k-48k-cell maps of docs/benchmarks.md, so a
/// budget below that is exceeded); then the budget only aborts the step that is running. A cut continuation of the
/// longest tour is kept when not longer (its kicks keep only what is not longer, so the cut state is never shorter
/// than the uncut step's result); a cut round of moves by measured lengths, and a cut chain, is dropped. Each step
/// keeps only a plan that is not longer (a shorter longest tour, or for a chain leximax-shorter sorted lengths), so
/// a run that completes more steps is never longer, and with `max_cycles` below what the budget reaches the plan
/// depends only on the seed.
/// @throw std::invalid_argument if there are no starts or a start is not a vertex.
OfflinePlan planPartitioned(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                            const PartitionOptions& options = PartitionOptions());

}  // namespace swarm_coverage
