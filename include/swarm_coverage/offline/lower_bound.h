/// @file lower_bound.h
/// A proven lower bound on the optimum of the min-max closed-walk coverage problem (thesis eqs. 4.1–4.3).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/offline/shortest_path_source.h"

namespace swarm_coverage {

/// The parts of the lower bound and their maximum.
struct CoverageLowerBound {
  int value = 0;            ///< max of every part below [moves]
  int previous = 0;         ///< max(counting, dead_end, colour, distance, reach): the bound before (g) - (j)
  int counting = 0;         ///< even ceil((|V| - k) / N) + 1, 0 when |V| = k
  int dead_end = 0;         ///< even ceil((|V| - k + |B|) / N) + 1 (B: pendant bridges, see (e)), 0 when |V| = k
  int pendant_bridges = 0;  ///< |B| of (e)
  int reach = 0;            ///< the least even L passing the flow test of (f), 0 when |V| = k
  int colour = 0;           ///< 2 ceil(max(|B - S|, |W - S|) / N): colour classes B, W without the starts S
  int distance = 0;         ///< 2 max_v min_i d(s_i, v)
  int cut_vertex = 0;       ///< even ceil((|V| - k + R) / N) + 1 (R: cut-vertex revisits, see (g)), 0 when |V| = k
  int cut_revisits = 0;     ///< R of (g): sum of E(C) over the outermost start-free cut components
  int reach_revisits = 0;   ///< the least even L passing the flow test of (h), 0 when |V| = k
  int cut_colour = 0;       ///< 2 ceil(max_X (|X - S| + R_X) / N) of (i): (c) with the revisits of (g) per colour
  int reach_layers = 0;     ///< the least even L >= previous passing the flow test of (j); 0 when |V| = k or when a
                            ///< network of (j) would exceed its work cap (kMaxLayerPairs in lower_bound.cpp)
  std::string kind;         ///< a one-line statement of the bound (for the result JSON)
};

/// Lower bound on L* = min over feasible plans of max_i l(P_i), for closed walks on a 4-connected grid.
///
/// Let |V| be the number of vertices reachable from the starts, k the number of distinct starts, N robots.
/// Proof.
/// (a) Counting. A closed walk v_0 v_1 ... v_l = v_0 of length l >= 1 visits at most l distinct vertices
///     (v_0..v_{l-1}), one of which is its start; a walk of length 0 visits only its start. So robot i
///     visits at most max(l_i - 1, 0) vertices that are not its own start, hence at most that many of the
///     |V| - k vertices that are no robot's start. They must all be visited: |V| - k <= sum_i max(l_i - 1, 0)
///     <= N (L - 1) when L >= 1, so L >= ceil((|V| - k) / N) + 1 whenever |V| > k.
/// (b) Parity. The grid graph is bipartite (colour (row + col) mod 2; every edge joins the two colours),
///     so every step of a walk changes colour and a closed walk has even length; in particular the longest
///     tour L* is even, and the bound of (a) may be rounded up to the next even number.
/// (c) Colour. Along a closed walk v_0 ... v_{l-1} v_l = v_0 of length l >= 2 the colours alternate, so
///     exactly l/2 of the slots v_0..v_{l-1} hold black vertices and l/2 white ones (a walk of length 0 has
///     no slot and covers only its start). Every black vertex that is no start therefore occupies a slot of a
///     robot with l_i >= 2: |B \ S| <= sum_i l_i / 2 <= N L / 2, so L >= 2 ceil(|B \ S| / N); the same for W.
/// (d) Distance. Every vertex v is visited by some robot i whose closed walk goes s_i -> v -> s_i, so its
///     length is >= 2 d(s_i, v) >= 2 min_j d(s_j, v); hence L* >= 2 max_v min_j d(s_j, v).
/// (e) Dead ends. Count a walk's moves by the vertex each arrives at. Call an edge (a, b) a pendant bridge
///     when removing it separates the far side C (containing b) from a, C holds no start, and a is no
///     start; B is the set of them (every cell of a one-cell-wide dead-end corridor of length k adds k, a
///     room behind a one-cell door 2). A robot i that moves (l_i >= 1) makes (1) one first arrival at each
///     vertex of U_i \ {s_i} (U_i: the vertices it visits), (2) for each pendant bridge (a, b) it crosses, the
///     move b -> a that leaves C, and (3) its last move, into s_i. These are distinct moves: the first
///     arrival at a comes before the robot can enter C (C is reached only through a and s_i is not in C), a
///     is not s_i, and the last move arrives at s_i, no first arrival and (a being no start) no move b -> a.
///     So l_i - 1 >= |U_i \ {s_i}| + |B_i|. Every non-start vertex lies in some U_i \ {s_i} of a moving
///     robot, and every pendant bridge is crossed by one (its far side must be visited and holds no start):
///     N (L - 1) >= sum over moving robots of (l_i - 1) >= |V| - k + |B|, so L >= ceil((|V| - k + |B|) / N)
///     + 1, rounded up to even by (b). It equals (a) on maps without pendant bridges.
/// (f) Reach. With L = max_i l_i, robot i visits at most l_i - 1 <= L - 1 vertices besides its start (the
///     argument of (a) for one walk) and only vertices within l_i / 2 <= L / 2 of s_i (the argument of (d)).
///     Giving each non-start vertex to one robot that visits it is thus an assignment in which every vertex
///     goes to a robot whose start lies within L / 2 of it and no robot gets more than L - 1: a flow of
///     |V| - k in the network source -> vertex (capacity 1) -> robot (when d(s_i, v) <= L / 2) -> sink
///     (capacity L - 1). Such a flow exists for L* itself, and its existence is monotone in L, so L* is at
///     least the least even L with a maximum flow of |V| - k (found by bisection, Dinic's algorithm on vertices
///     grouped by their set of eligible starts). It combines (a) and (d) where the robots' reachable shares are
///     uneven (many robots, or starts crowded on one side of the map).
/// (g) Cut vertices. Call (v, C) a cut pair when v is no start, C is a connected component of G - v and C holds no
///     start (a dead-end corridor, a room behind a one-cell door, any region that only v joins to the rest).
///     Every walk that enters C does so from v and, as its start lies outside, leaves C into v again: its visits
///     to C come in C-excursions v c_1 ... c_m v (c_j in C). Let T(C) be the number of moves of all robots made
///     in C-excursions. For the cut pairs (v', C') with v' in C (then C' is inside C) take the outermost ones;
///     they are disjoint and no v' lies in another C' (a C' holding some v'' holds that pair's component too).
///     Claim: T(C) >= |C| + E(C), with E(C) the larger of 1 + sum over the outermost C' of E(C') (plus 1 when
///     that makes |C| + E(C) odd) and 2 max(sigma + 1, tau) - |C| (colours, below). Proof by induction on |C|. The
///     C-excursion moves contain, disjointly: (1) the moves of the C'-excursions, T(C') >= |C'| + E(C') for each
///     outermost C' (disjoint: their moves arrive in C' u {v'}, and two excursions at one v' are different segments of
///     walks); (2) for each vertex u of C outside every C', a first arrival at u of some robot (not in (1): a (1)-move
///     into v' comes out of C', after v' was visited); (3) the last move of each C-excursion, into v (at least one; v
///     is outside C and every C'). So T(C) >= |C| + 1 + sum E(C'). Every excursion is a closed walk, of even length by
///     (b), so T(C) is even, which gives the rounding. Colours: the ell arrivals of an excursion of length ell
///     alternate in colour and the last is v, so ell / 2 - 1 of them are cells of C of v's colour and ell / 2
///     cells of the other colour; each cell of C is arrived at, so T(C) / 2 - 1 >= sigma (the cells of C of
///     v's colour) and T(C) / 2 >= tau (the others): T(C) >= 2 max(sigma + 1, tau). E(C) is the larger of the
///     two, minus |C| for the second (a 3x3 room whose door cell v has the colour of its corners: sigma = 5,
///     T >= 12 where |C| + 1 = 10). In both cases E(C) >= 1 + sum E(C'). (A corridor of k cells off v: E = k, 2k moves
///     in all; a room of 4 cells behind a one-cell door d: E = 3, i.e. 8 moves from the cell in front of d; part (e)
///     counts 2.) Now count all moves: the outermost cut pairs' T(C) (disjoint as above), one first arrival at each
///     non-start vertex outside them, and each moving robot's last move (into its start: neither of the others,
///     since C and v hold no start). So sum_i l_i >= |V| - k + M + R with R = sum of the outermost E(C) and M
///     robots moving, N (L - 1) >= sum over moving robots of (l_i - 1) >= |V| - k + R, and
///     L >= ceil((|V| - k + R) / N) + 1, rounded up to even. Each bridge of (e) is one cut pair (a, C), and E(C)
///     is at least the number of cut pairs inside C, so R >= |B| and (g) >= (e).
/// (g') Start pairs. Let C_1 .. C_m be the start-free components of G - s at a start s. Their visits are
///     excursions from s too, and T(C_j) >= |C_j| + E(C_j) by the same induction, but an excursion's last move
///     may be a robot's last move, counted in M above; at most r_s of them are (the robots starting at s), and
///     each is the end of an excursion. So the moves of those excursions that are no last move number at least
///     sum_j (|C_j| + E(C_j)) - r_s, and, leaving out the excursion ends in (3) of the induction, at least
///     sum_j (|C_j| + sum of E(C') over the outermost cut pairs C' in C_j). The second part is already in R
///     (those C' are outermost cut pairs of (g)); the first adds max(0, sum_j e(C_j) - r_s) with
///     e(C_j) = E(C_j) - sum E(C'), for each start s. (A plus of arms of 2 cells round a start, one robot:
///     4 arms of e = 1 and 4 nested pairs of E = 1 give R = 4 + 3, L >= 8 + 7 + 1 = 16, the optimum; (e)
///     gives 14.)
/// (h) Reach with revisits. The induction of (g) also shows that the moves of the plan contain, all disjoint:
///     one first arrival at each non-start vertex (by a robot that visits it) and, for every cut pair (v, C),
///     e(C) = E(C) - sum E(C') further moves made in C-excursions (the moves left in T(C) after the first
///     arrivals in C and the nested pairs' own e), and for each start s the max(0, sum e(C) - r_s) moves of
///     (g') in the excursions of its start pairs (robots within L / 2 - 1 of s). No move is a last move, so
///     each robot makes at most L - 1 of them. A robot making a move in a C-excursion visits a cell c of C,
///     and d(s_i, c) >= d(s_i, v) + 1, so d(s_i, v) <= L / 2 - 1. So the flow of (f) with, besides the
///     vertices, e(C) units per cut pair that may go to robots within L / 2 - 1 of v must reach |V| - k + R;
///     the least even L for which it does is a lower bound, and it is >= (f) (more demand) and >= (g) (the
///     capacities alone).
/// (i) Colour with revisits. Count the arrivals of colour X (moves into a vertex of colour X): in a closed walk
///     of length l they are l / 2 by (c), so N L / 2 >= the arrivals of colour X of all robots. These include,
///     disjointly, a first arrival at each non-start vertex of colour X outside the outermost cut components of
///     (g) and (g') (a start pair counts here as a whole: last moves are arrivals too), and the arrivals of
///     colour X in those components' excursions, T(C) / 2 >= (|C| + E(C)) / 2 of them (each excursion is
///     closed). So N L / 2 >= |X - S| + R_X with R_X = sum over the outermost C of (|C| + E(C)) / 2 - |X n C|
///     (>= 0, as E(C) >= 2 max(sigma + 1, tau) - |C|), and L >= 2 ceil((|X - S| + R_X) / N) for both
///     colours X.
/// (j) Layered reach per colour (issue 15: rooms behind doors, where (f) and (c) each leave slack that only their
///     combination removes). Take robot i's closed walk of length l_i <= L and a colour X. Its l_i slots
///     v_0 .. v_{l_i - 1} hold l_i / 2 vertices of colour X by (c). If it visits a vertex at distance >= d >= 1 from
///     s_i, it has, before the first such slot, one slot at each distance 0, 1, .., d-1, and after the last one a
///     slot at each distance d-1, .., 1 (a move changes the distance by at most 1, and v_{l_i} = v_0): 2 d - 1 slots
///     nearer than d, whose colours are known (a vertex at distance delta from s_i has the colour of s_i when delta
///     is even). So at most c_i(X, d) = L / 2 - (the slots of colour X among those 2 d - 1) of its slots hold
///     vertices of colour X at distance >= d, and none when c_i(X, d) <= 0. Giving each non-start vertex of colour X
///     to one robot that visits it is then a flow of |X - S| in the network source -> layer (i, 1) -> layer (i, 2)
///     -> .. (capacities c_i(X, 1), c_i(X, 2), ..; robots sharing a start pooled), layer (i, d) -> each vertex at
///     distance exactly d from s_i -> sink (capacity 1): the sets "distance >= d" are nested, so the chain carries
///     every constraint. c_i(X, d) never grows with d and is <= 0 beyond L / 2, so a vertex farther than the last
///     layer with a positive capacity cannot go to robot i. Deep starts (more than 16 distances) share a layer among
///     several distances (a vertex goes to the deepest layer at or below its distance): that drops constraints only.
///     So when a colour's maximum flow is below |X - S| at some L, no plan has all walks <= L, and L* > L. The
///     search (gallop, then bisection) returns an even L whose predecessor L - 2 failed (or its starting value,
///     itself a bound), hence a lower bound; without shared layers the test is monotone in L and it is the least
///     passing L. It is >= (c) (layer 1 alone) and implies (f)'s test (c_i(B, d) + c_i(W, d) = L - 2 d + 1 <= L - 1).
///     On room-32-32-4 with 50 spread robots it gives 18 where every other part gives at most 16 (the optimum is 20).
/// All hold for every feasible plan, so their maximum is a lower bound.
/// Vertices not reachable from any start are ignored (they cannot be covered).
/// @throw std::invalid_argument if there are no starts or a start is not a vertex.
CoverageLowerBound closedWalkLowerBound(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                                        const ShortestPathSource& paths);

/// The same bound, with the distances of (d) from one breadth-first search from all starts (O(|V|), no
/// distance source needed).
/// @throw std::invalid_argument if there are no starts or a start is not a vertex.
CoverageLowerBound closedWalkLowerBound(const NavigationGraph& graph, const std::vector<VertexId>& starts);

/// The cut pairs (v, C) of closedWalkLowerBound (g) and (h) in the part of a graph reachable from the starts.
struct CutVertexRevisits {
  long total = 0;                 ///< R of (g): sum of E(C) over the outermost cut pairs
  long colour_extra[2] = {0, 0};  ///< R_X of (i) for X = (row + col) mod 2
  /// every cut pair: (v, e(C)), e(C) = E(C) - sum of E(C') over the outermost pairs nested in C (>= 1)
  std::vector<std::pair<VertexId, int>> at;
  /// per start s with start pairs: (s, the sum of their e(C) minus the robots at s), when positive (g')
  std::vector<std::pair<VertexId, int>> at_starts;
};

/// The cut pairs of closedWalkLowerBound (g), from one depth-first search (Tarjan's articulation points), O(|V|).
/// @throw std::invalid_argument if there are no starts or a start is not a vertex.
CutVertexRevisits cutVertexRevisits(const NavigationGraph& graph, const std::vector<VertexId>& starts);

/// |B| of closedWalkLowerBound (e): the pendant bridges of the part of `graph` reachable from the starts.
/// @throw std::invalid_argument if there are no starts or a start is not a vertex.
int countPendantBridges(const NavigationGraph& graph, const std::vector<VertexId>& starts);

}  // namespace swarm_coverage
