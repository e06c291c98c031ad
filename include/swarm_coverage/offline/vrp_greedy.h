/// @file vrp_greedy.h
/// The greedy planners for the min-max Vehicle Routing Problem of thesis chapter 4 (§4.2–§4.5).
///
/// Problem (eqs. 4.1–4.3): N robots, robot i starts at s_i; find closed walks P_i (from s_i back to s_i) on
/// the navigation graph that together visit every free vertex and minimise L = max_i l(P_i) [moves].
///
/// All planners follow Algorithm 6: U holds the vertices still to insert (every vertex except the starts);
/// each tour starts as (s_i, s_i); at each iteration every triple <v, i, p> (v in U, robot i, position p
/// between the start and the end of P_i) is tested, l_i^tent = l(P_i^<v,i,p>), and the triple with the
/// smallest increment delta = l_i^min - L (eq. 4.4), L the current longest tour, is applied.
///
/// Tie-breaking (deterministic): Algorithm 6 updates its choice only on a strict improvement while looping
/// v in increasing vertex id, then i in increasing robot index, then p in increasing position, so among equal
/// increments the smallest v wins, then the smallest i, then the smallest p. Every planner here, the fast one
/// included, returns exactly that triple.
#pragma once

#include <vector>

#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/offline/offline_plan.h"
#include "swarm_coverage/offline/shortest_path_source.h"

namespace swarm_coverage {

/// VRP Greedy Nearest Neighbour (thesis §4.3).
///
/// The tour P_i is always a full closed walk of the graph (contextual insertion). The thesis prints the
/// admissibility condition as "e(P(p-1), v) = 1 and e(P(p-1), v) = 1". Requiring also e(v, P(p)) = 1 cannot
/// be the intended reading: a 4-connected grid is bipartite, so two consecutive walk vertices never share a
/// neighbour and the planner would stop after its first insertion even for one robot, against the text
/// ("with a single robot there always exists a neighbour unvisited vertex"). We therefore read the condition
/// as printed: v must be a neighbour of P(p-1) (the step there is one edge); the way back from v to P(p) is
/// the shortest walk found by A* (as in §4.4). Vertices on inserted walks leave U. The planner reports
/// kStuck when no vertex of U neighbours any tour (e.g. a start's component is exhausted).
/// @throw std::invalid_argument if there are no starts or a start is not a vertex.
OfflinePlan planGreedyNearestNeighbour(const NavigationGraph& graph, const std::vector<VertexId>& starts);

/// VRP Greedy A* (thesis §4.4): as Nearest Neighbour, but any v in U may be inserted at any position p; the
/// inserted walk is "way there + v + way back" (eq. 4.5), both found by the optimal A* of findPathAStar.
/// Contextual insertion: the tours are full walks and every vertex on an inserted walk leaves U.
/// Intended for small maps (it runs A* for every tested triple, as the thesis did; results are memoised).
/// @throw std::invalid_argument if there are no starts or a start is not a vertex.
OfflinePlan planGreedyAStar(const NavigationGraph& graph, const std::vector<VertexId>& starts);

/// VRP Greedy with Floyd–Warshall and post-insertion of shortest paths (thesis §4.5), faithful version.
///
/// Tours hold only the inserted vertices; l(P_i) is the sum of d over consecutive tour vertices, d taken
/// from `paths` (Algorithm 7's matrix); only the chosen v leaves U; the shortest walks between consecutive
/// tour vertices are inserted once at the end (post-insertion). This is the plain triple loop of Algorithm 6,
/// O(|V|^3 N) overall (l^tent is evaluated in O(1) as l_i - d(a,b) + d(a,v) + d(v,b), the same value the
/// thesis obtained by re-measuring the tentative path).
/// @throw std::invalid_argument if there are no starts or a start is not a vertex.
OfflinePlan planGreedyFloydWarshall(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                                    const ShortestPathSource& paths);

/// The same planner as planGreedyFloydWarshall, same result (same tie-breaking), made incremental: for every
/// vertex of U and every tour it keeps the cheapest insertion (cost, smallest position); after an insertion
/// into tour i only tour i's entries change: O(1) per vertex (compare with the two new edges, shift the
/// position), and a rescan of P_i only when the vertex's best edge was the one split and neither new edge is
/// as cheap. Each iteration then scans |U| x N entries for the global choice: typically O(|V|^2 N) overall.
/// With an AllPairsPaths source the distance lookups are inlined.
/// @throw std::invalid_argument if there are no starts or a start is not a vertex.
OfflinePlan planGreedyFloydWarshallFast(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                                        const ShortestPathSource& paths);

}  // namespace swarm_coverage
