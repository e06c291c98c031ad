/// @file transition_matrix.h
/// PatrolGRAPH*'s transition matrix P and its offline phase (thesis §3.4, eqs. 3.1-3.10): the stationary
/// visit frequencies lambda(P) and the search for a P whose lambda(P) matches a prescribed lambda*.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/online/count_map.h"

namespace swarm_coverage {

/// A row-stochastic matrix supported on the directed edges of a navigation graph (eqs. 3.1, 3.2, 3.4):
/// p_ij > 0 only for neighbours, sum_j p_ij = 1 for every vertex with a neighbour. Stored sparsely, one
/// probability per directed edge in EdgeIndex numbering.
class TransitionMatrix {
 public:
  /// The uniform matrix of eq. 3.3, p_ij = 1 / |E_i|.
  static TransitionMatrix uniform(const NavigationGraph& graph);

  /// @param probabilities one per directed edge of `index`.
  /// @throw std::invalid_argument if the size is wrong, an entry is negative or not finite, or a row of a
  /// vertex with neighbours does not sum to 1 within 1e-9.
  TransitionMatrix(std::shared_ptr<const EdgeIndex> index, std::vector<double> probabilities);

  /// p of directed edge `edge_id`.
  double probability(int edge_id) const { return p_[edge_id]; }
  /// p_ij, 0 for non-adjacent vertices.
  double probability(VertexId from, VertexId to) const;
  const std::vector<double>& probabilities() const { return p_; }
  const EdgeIndex& edgeIndex() const { return *index_; }
  std::shared_ptr<const EdgeIndex> sharedEdgeIndex() const { return index_; }
  /// The smallest entry on an edge (the epsilon of eq. 3.9 that P satisfies); 1 for an edgeless graph.
  double minEdgeProbability() const;

 private:
  std::shared_ptr<const EdgeIndex> index_;
  std::vector<double> p_;
};

/// Stationary distribution lambda(P) of eq. 3.5 with C = 1, indexed like graph.vertices() (dense index).
/// Sparse LU, fast up to tens of thousands of vertices.
/// @throw std::invalid_argument if the graph is not connected (P not irreducible) or P is not of `graph`.
Eigen::VectorXd stationaryDistribution(const NavigationGraph& graph, const TransitionMatrix& p);

/// The objective of eq. 3.7, f(P) = ||lambda* - lambda(P)||^2, and (if `gradient` is not null) its exact
/// gradient d f / d p_e per directed edge e (see optimizeTransitionMatrix for the formula; defined up to a
/// constant per row, which no stochastic perturbation sees). `target` as in optimizeTransitionMatrix.
/// @throw std::invalid_argument as stationaryDistribution, or for a bad target.
double offlineObjective(const NavigationGraph& graph, const TransitionMatrix& p, const std::vector<double>& target,
                        std::vector<double>* gradient);

/// How the offline phase solves eq. 3.7.
enum class OfflinePhaseMethod {
  /// The convex flow program (stationary_flow_program.h) with Ipopt: the global optimum at any size, with a
  /// weak-duality certificate. The default.
  kFlowProgram,
  /// The earlier local method: spectral projected gradient on eq. 3.7 (see optimizeTransitionMatrix); at
  /// most max_vertices vertices, no certificate. Kept as an independent second method for tests.
  kProjectedGradient,
};

/// Name of a method as reports print it: "flow-program" or "projected-gradient".
std::string offlinePhaseMethodName(OfflinePhaseMethod method);

/// Options of the offline phase.
struct TransitionOptimizerOptions {
  /// Floor on every edge probability (eq. 3.9; the thesis gives no value); needs epsilon * Delta(G) <= 1.
  /// 0.1 because a small floor lets P become nearly reducible where lambda* is unattainable (dead ends,
  /// unequal colour classes): measured on 6x6/8x8 omega 1-3 maps with 3 robots, single coverage took 10-70x
  /// longer than uniform P at 1e-3, 1.1-2.3x at 0.1, for residuals only 2-30% higher.
  double epsilon = 0.1;
  OfflinePhaseMethod method = OfflinePhaseMethod::kFlowProgram;
  /// Certified when residual - lower_bound <= this (absolute, in the units of ||lambda* - lambda||_2; each
  /// lambda_i is 1/|V|, 2e-5 on Berlin_1_256). Berlin_1_256 ends 4.5e-10 above its bound (relative gap of the
  /// squares 2.3e-5), the small maps of the tests below 1e-10.
  double certificate_tolerance = 1e-9;
  int max_iterations = 2000;  ///< projected gradient: iteration budget of each of its two phases
  double tolerance = 1e-10;   ///< projected gradient: stop when ||lambda* - lambda(P)||_2 falls below this
  int max_vertices = 2500;    ///< projected gradient: refuse larger graphs (each iteration is a sparse LU)
};

/// Outcome of the offline phase.
struct TransitionOptimizationResult {
  explicit TransitionOptimizationResult(TransitionMatrix matrix) : p(std::move(matrix)) {}
  TransitionMatrix p;             ///< the optimised matrix (feasible: rows stochastic, edges >= epsilon)
  double residual = 0.0;          ///< ||lambda* - lambda(P)||_2 at the result (lambda(P) by sparse LU)
  double uniform_residual = 0.0;  ///< the same for the uniform P of eq. 3.3
  /// Certified: no feasible P has a smaller residual than this (weak duality; 0 for the projected gradient).
  double lower_bound = 0.0;
  int iterations = 0;       ///< solver iterations (barrier iterations, or gradient iterations)
  bool converged = false;   ///< residual < 1e-6 (lambda* met), certified, or a stationary point (gradient)
  bool certified = false;   ///< residual - lower_bound <= certificate_tolerance: P is a global optimum of eq. 3.7
  std::string method;       ///< offlinePhaseMethodName of the method that ran
  double seconds = 0.0;     ///< wall-clock time of the computation [s]
  /// The relative duality gap (residual^2 - lower_bound^2) / residual^2, 0 when lambda* is met.
  double relativeGap() const;
};

/// PatrolGRAPH*'s offline phase (thesis §3.4.1): minimises (lambda* - lambda(P))^T (lambda* - lambda(P))
/// (eq. 3.7) over row-stochastic P with p_ij >= epsilon on edges and 0 elsewhere (eqs. 3.8-3.10). The
/// objective is the thesis's, unchanged; only the way of solving it differs by `options.method`.
///
/// kFlowProgram (default): eq. 3.7 rewritten exactly as a convex quadratic program over stationary edge
/// flows x_ij = lambda_i p_ij (see solveStationaryFlowProgram), solved by Ipopt's interior point method;
/// the result carries a lower bound from the program's Lagrange dual, so `certified` says the residual is
/// the global optimum within certificate_tolerance. Where lambda* is attainable the residual is ~0 (a P
/// reversible w.r.t. lambda*, symmetric edge weights for the uniform lambda*, is one such point); where it
/// is not (dead ends, unequal checkerboard classes) the residual is the certified minimum. Grid graphs are
/// bipartite (classes X, Y) and a walk alternates classes, so lambda(X) = lambda(Y) = 1/2 for every P:
/// uniform lambda* needs |X| = |Y|; otherwise ||lambda* - lambda||^2 >= sum over classes K of
/// |K| (1/(2|K|) - 1/|V|)^2, reached on odd free grids (tested). Cost: see docs/benchmarks.md (Berlin_1_256).
///
/// kProjectedGradient: spectral projected gradient (SPG: Birgin, Martinez, Raydan 2000; Barzilai-Borwein
/// steps, a non-monotone Armijo search, every iterate feasible), in two phases from the uniform P of eq. 3.3:
/// 1. the convex balance problem min ||P^T lambda* - lambda*||^2 over the same constraints, O(|E|) per
///    iteration; its zero is an exact solution of eq. 3.7 whenever one exists (lambda* stationary for P);
/// 2. eq. 3.7 itself on the exact gradient of the stationary distribution: with lambda from the sparse
///    system (I - P)^T lambda = 0, 1^T lambda = 1, a stochastic perturbation dP moves lambda by
///    d lambda = M^-1 (dP^T lambda) (M the system matrix), so d f / d p_ij = 2 lambda_i h_j with
///    h = M^-T (lambda - lambda*) (the fundamental-matrix form of the derivative).
/// Each row is projected onto {x : sum x = 1, x_j >= epsilon on its edges}. Each phase-2 iteration is a
/// sparse LU, so it is slow beyond a few hundred vertices and may stop short of the optimum (issue 16).
/// @param target lambda* per vertex (dense index, graph.vertices() order), positive weights that are
/// normalised to sum 1; empty = uniform 1/|V| (MRUFC). Larger weights give a region priority.
/// @throw std::invalid_argument if the graph is empty, not connected, the target has the wrong size or a
/// non-positive entry, epsilon is outside (0, 1/Delta(G)], or (projected gradient) |V| > max_vertices.
TransitionOptimizationResult optimizeTransitionMatrix(const NavigationGraph& graph,
                                                      const std::vector<double>& target = {},
                                                      const TransitionOptimizerOptions& options = {});

/// The text saveTransitionMatrix writes. @throw std::invalid_argument if P is not of `graph`.
std::string formatTransitionMatrix(const TransitionMatrix& p, const NavigationGraph& graph);

/// Writes P as text: a header "swarm_coverage-transition-matrix 1", "grid W H", "edges M", then one line
/// "FROM TO P" per directed edge (cell ids, P with 17 significant digits). Written atomically.
/// @throw std::runtime_error if the file cannot be written.
void saveTransitionMatrix(const TransitionMatrix& p, const NavigationGraph& graph, const std::string& path);

/// Reads a file written by saveTransitionMatrix for `graph`.
/// @throw FileFormatError ("FILE:LINE: reason") if the file cannot be opened (line 0), is malformed, is for
/// another grid, misses or repeats an edge, or is not row-stochastic.
TransitionMatrix loadTransitionMatrix(const NavigationGraph& graph, const std::string& path);

}  // namespace swarm_coverage
