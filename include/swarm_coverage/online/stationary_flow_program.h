/// @file stationary_flow_program.h
/// PatrolGRAPH*'s offline phase (thesis §3.4.1, eq. 3.7) as a convex quadratic program over stationary
/// edge flows, solved with COIN-OR Ipopt (interior point, MUMPS sparse LDL^T with SCOTCH ordering), and the
/// weak-duality bound that certifies it.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/online/count_map.h"

namespace swarm_coverage {

/// Lagrange multipliers of the stationary flow program's equality rows (see solveStationaryFlowProgram),
/// in the program's scaled units. Any values give a valid lower bound through stationaryFlowDualBound.
struct StationaryFlowMultipliers {
  std::vector<double> out;  ///< per vertex (dense index): the out-flow row
  std::vector<double> in;   ///< per vertex (dense index): the in-flow row
  double total = 0.0;       ///< the row sum(Lambda) = N
};

/// Outcome of solveStationaryFlowProgram.
struct StationaryFlowSolution {
  bool solved = false;               ///< Ipopt ended normally (the bound below is valid either way)
  std::vector<double> p;             ///< one probability per directed edge (EdgeIndex order), feasible
  StationaryFlowMultipliers dual;    ///< Ipopt's multipliers (sign-converted; stationaryFlowDualBound repairs them)
  double lower_bound_squared = 0.0;  ///< certified: ||lambda* - lambda(P)||^2 >= this for every feasible P
  int iterations = 0;                ///< interior-point iterations
};

/// Solves eq. 3.7 globally: min ||lambda* - lambda(P)||^2 over row-stochastic P with p_ij >= epsilon on the
/// edges of `graph` and 0 elsewhere (eqs. 3.8-3.10).
///
/// Why it is convex. With the edge flows x_ij = lambda_i p_ij, P is feasible with stationary distribution
/// lambda exactly when x is a circulation (out-flow of i = in-flow of i = lambda_i, sum lambda = 1) with
/// x_ij >= epsilon lambda_i; conversely p_ij = x_ij / lambda_i is such a P (the graph is connected, so
/// every lambda_i > 0 and P is irreducible). Eq. 3.7 is thus a strictly convex quadratic in lambda over a
/// polyhedron of (lambda, x): its optimal lambda is unique and the program has no spurious local minima.
/// A P reversible w.r.t. lambda* (symmetric flows) is one feasible point when lambda* is attainable; the
/// program allows any circulation, so it also finds the non-reversible optima.
///
/// Program (scaled so its numbers are O(1): Lambda = N lambda, t = N lambda*, y_ij = x_ij N - eps Lambda_i):
///   min sum_i (Lambda_i - t_i)^2
///   out_i:  sum_j y_ij - (1 - deg_i eps) Lambda_i = 0                    (all i)
///   in_j:   sum_i (eps Lambda_i + y_ij) - Lambda_j = 0                    (all j but the last, redundant)
///   total:  sum_i Lambda_i = N,       y >= 0, Lambda free.
/// An interior point method ends near the relative interior of the optimal face, so among the many optimal P
/// it picks one with as few edges at the epsilon floor as the optimum allows (no vertex solution). Ipopt runs
/// until its tolerance 1e-10, or stops when the barrier parameter is at its floor and the KKT system needs
/// regularisation; either way lower_bound_squared (weak duality) says how close the point is. The returned P
/// is x_ij / out_i, each row projected onto {sum 1, >= eps} to remove rounding. Sets OpenBLAS (if that is the
/// BLAS) to one thread for the process: its waiting threads spin, which costs more than they gain on a
/// shared machine.
/// @param lambda_star positive, sums to 1, indexed like graph.vertices().
/// @throw std::invalid_argument if the graph is empty or not connected, a degree is above 4, epsilon is
/// outside (0, 1/Delta(G)], or lambda_star has the wrong size.
StationaryFlowSolution solveStationaryFlowProgram(const NavigationGraph& graph, const EdgeIndex& index,
                                                  const Eigen::VectorXd& lambda_star, double epsilon);

/// The Lagrange dual function of the program above at `dual`, divided by N^2: by weak duality a lower bound
/// on ||lambda* - lambda(P)||^2 for EVERY feasible P. Needs dual feasibility, out_i + in_j <= 0 for each
/// directed edge i -> j (the in-multiplier of the last vertex counts as 0); where that fails, the out
/// multipliers are lowered first (which keeps the bound valid), so any input yields a valid bound.
/// Closed form: sum_rows u b + sum_i min_L [(L - t_i)^2 - r_i L] with r = A_Lambda^T u, i.e. -r_i t_i - r_i^2/4.
/// @throw std::invalid_argument on sizes that do not match the graph.
double stationaryFlowDualBound(const NavigationGraph& graph, const EdgeIndex& index,
                               const Eigen::VectorXd& lambda_star, double epsilon, StationaryFlowMultipliers dual);

}  // namespace swarm_coverage
