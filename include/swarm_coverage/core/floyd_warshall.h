/// @file floyd_warshall.h
/// All-pairs shortest paths with a parent matrix: thesis section 4.5, Algorithm 7.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {

/// Floyd–Warshall all-pairs shortest paths with the parent matrix of thesis Algorithm 7 (section 4.5).
///
/// Initialisation as in the thesis: D <- G (d_ii = 0, d_ij = edge cost, infinity without an edge);
/// p_ij = -1 if i == j or d_ij == infinity, else p_ij = i. Relaxation: if d_ik + d_kj < d_ij then
/// d_ij = d_ik + d_kj and p_ij = p_kj, so p_ij is always "the vertex right before j" on a shortest i -> j
/// path and a path is recovered by recursing on p_ij.
///
/// Loop order (a deliberate deviation from the printed pseudo-code): the thesis prints the loops nested
/// i, j, k with k innermost. That order computes each d_ij once, from d_ik and d_kj values that may not be
/// final yet, and can leave a longer-than-shortest distance (test FloydWarshall.PrintedLoopOrderIsWrong
/// shows a 5-vertex example). We use the standard order with k outermost, which is correct and is what the
/// accompanying text describes ("at iteration k, d_ij is the shortest path using nodes 1..k as intermediates").
///
/// Memory is dense: n x n distances (double) and parents (int), O(n^3) time, so it is meant for small or
/// weighted graphs; for large unit-cost graphs use DistanceOracle.
class FloydWarshall {
 public:
  /// Largest number of vertices accepted (n^2 doubles + ints = 300 MB and ~1.25e11 relaxations at 5000).
  static constexpr int kMaxVertices = 5000;
  /// Distance between mutually unreachable vertices.
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  /// Unit edge costs over the free vertices of `graph` (dense rows via NavigationGraph::denseIndex);
  /// distance() and path() take and return cell ids.
  /// @throw std::invalid_argument when the graph has more than kMaxVertices vertices.
  explicit FloydWarshall(const NavigationGraph& graph);

  /// A weighted graph given as a dense n x n cost matrix: costs[i][j] is the cost of edge i -> j (>= 0),
  /// kInfinity when there is no edge; the diagonal is ignored (d_ii = 0). The graph may be directed.
  /// Vertex ids are the matrix indices 0..n-1.
  /// @throw std::invalid_argument if the matrix is not square, has a negative or NaN entry, or n > kMaxVertices.
  explicit FloydWarshall(const std::vector<std::vector<double>>& costs);

  /// As above with integer costs; any negative entry means "no edge".
  /// @throw std::invalid_argument if the matrix is not square or n > kMaxVertices.
  explicit FloydWarshall(const std::vector<std::vector<int>>& costs);

  /// Number of vertices n.
  int vertexCount() const { return n_; }

  /// Shortest distance u -> v (moves for a NavigationGraph), kInfinity when unreachable.
  /// @throw std::invalid_argument if u or v is not a vertex.
  double distance(VertexId u, VertexId v) const;
  /// True when v is reachable from u. @throw std::invalid_argument if u or v is not a vertex.
  bool reachable(VertexId u, VertexId v) const { return distance(u, v) < kInfinity; }
  /// p_uv: the vertex right before v on the shortest u -> v path; -1 when u == v or v is unreachable.
  /// @throw std::invalid_argument if u or v is not a vertex.
  VertexId parent(VertexId u, VertexId v) const;
  /// Shortest path u -> v recovered from the parent matrix: u first, v last; {u} when u == v; empty when
  /// v is unreachable from u. @throw std::invalid_argument if u or v is not a vertex.
  std::vector<VertexId> path(VertexId u, VertexId v) const;

 private:
  void initialise(int n);
  void run();
  int indexOf(VertexId id) const;

  int n_ = 0;
  std::vector<double> dist_;   // row-major n x n
  std::vector<int> parent_;    // row-major n x n, dense indices
  std::vector<VertexId> ids_;  // dense index -> vertex id (empty: ids are indices)
  std::vector<int> index_of_;  // vertex id -> dense index (empty: ids are indices)
};

}  // namespace swarm_coverage
