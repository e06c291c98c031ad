/// @file navigation_graph.h
/// The navigation graph G_N = (V, E) of thesis section 1.4: one vertex per free cell, 4-connected.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "swarm_coverage/core/grid_map.h"

namespace swarm_coverage {

/// Read-only view of a contiguous range of vertex ids (the neighbours of one vertex).
class VertexRange {
 public:
  VertexRange(const VertexId* begin, const VertexId* end) : begin_(begin), end_(end) {}
  const VertexId* begin() const { return begin_; }
  const VertexId* end() const { return end_; }
  int size() const { return static_cast<int>(end_ - begin_); }
  bool empty() const { return begin_ == end_; }
  VertexId operator[](int i) const { return begin_[i]; }

 private:
  const VertexId* begin_;
  const VertexId* end_;
};

/// Labels of the connected components of a graph.
struct Components {
  /// Component index per cell id; -1 for blocked cells. Components are numbered 0.. in order of
  /// their smallest vertex id.
  std::vector<int> label;
  /// Number of vertices in each component.
  std::vector<int> size;
  int count() const { return static_cast<int>(size.size()); }
};

/// The 4-connected navigation graph over the free cells of a GridMap (thesis 1.4, ch. 2).
///
/// Vertex ids are cell ids (`row * width + col`), so ids of blocked cells are simply not vertices.
/// Adjacency is stored compactly (CSR over all cells, O(|V| + |E|) memory); every edge costs one move.
/// Neighbours are listed in increasing id order: up, left, right, down.
class NavigationGraph {
 public:
  NavigationGraph() = default;
  explicit NavigationGraph(GridMap map);

  const GridMap& map() const { return map_; }
  /// Number of possible ids (width * height), i.e. the size of any per-cell array.
  int cellCount() const { return map_.cellCount(); }
  /// |V|, the number of free cells.
  int vertexCount() const { return static_cast<int>(vertices_.size()); }
  /// |E|, the number of undirected edges.
  int edgeCount() const { return static_cast<int>(adjacency_.size()) / 2; }

  /// True when `id` is a cell id of a free cell.
  bool isVertex(VertexId id) const { return map_.contains(id) && dense_index_[id] >= 0; }
  /// The free cells in increasing id order.
  const std::vector<VertexId>& vertices() const { return vertices_; }
  /// Position of vertex `id` in vertices() (0..|V|-1), or -1 when `id` is not a vertex.
  int denseIndex(VertexId id) const { return map_.contains(id) ? dense_index_[id] : -1; }

  /// N(v), empty for a blocked cell. @throw std::out_of_range outside the grid.
  VertexRange neighbours(VertexId id) const;
  /// |N(v)|.
  int degree(VertexId id) const { return neighbours(id).size(); }
  /// True when u and v are both vertices joined by an edge.
  bool adjacent(VertexId u, VertexId v) const;

  /// delta(G), the minimum degree over the vertices (0 for an empty graph).
  int minDegree() const;
  /// Delta(G), the maximum degree over the vertices (0 for an empty graph).
  int maxDegree() const;

  /// Connected components (breadth-first labelling).
  Components components() const;

  /// Marks which cells are reachable from any of `starts`.
  /// @throw std::invalid_argument if a start is not a vertex.
  std::vector<bool> reachableFrom(const std::vector<VertexId>& starts) const;

  /// Centre of vertex `id` in the map frame [m] (GridMap's convention).
  std::pair<double, double> position(VertexId id) const { return {map_.cellCenterX(id), map_.cellCenterY(id)}; }

 private:
  GridMap map_;
  std::vector<VertexId> vertices_;
  std::vector<int> dense_index_;
  std::vector<int> offsets_;  // CSR: neighbours of id are adjacency_[offsets_[id] .. offsets_[id + 1])
  std::vector<VertexId> adjacency_;
};

/// Checks that the starts are usable on `graph` and counts the free cells they cannot reach.
/// Returns an empty string when all starts are vertices; otherwise a message saying which start is
/// outside the grid or on an obstacle. `unreachable` receives the number of free cells not reachable
/// from the starts (0 when a start is invalid).
std::string validateStarts(const NavigationGraph& graph, const std::vector<VertexId>& starts, int* unreachable);

/// A copy of `map` where every free cell not reachable from `starts` is blocked, so that coverage of
/// the result covers exactly the reachable part (interfaces.md, "--allow-unreachable").
/// @throw std::invalid_argument if a start is not a free cell.
GridMap blockUnreachable(const NavigationGraph& graph, const std::vector<VertexId>& starts);

}  // namespace swarm_coverage
