/// @file bfs_distances.h
/// One-to-all shortest paths on the unit-cost navigation graph by breadth-first search (thesis 1.4, 4.5).
#pragma once

#include <vector>

#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {

/// Distance value of a cell that cannot be reached (or is blocked) in BFS results.
constexpr int kUnreachable = -1;

/// Breadth-first shortest-path tree from one source over the 4-connected navigation graph, every move
/// costing 1. Arrays are indexed by cell id (size NavigationGraph::cellCount()).
struct ShortestPathTree {
  /// The source vertex.
  VertexId source = -1;
  /// Moves from the source to each cell; kUnreachable (-1) for blocked or unreachable cells.
  std::vector<int> distance;
  /// The vertex right before each cell on its shortest path from the source (the first vertex at distance
  /// d-1 that reached it, neighbours being expanded in increasing id order); -1 for the source itself and for
  /// unreachable or blocked cells.
  std::vector<VertexId> parent;

  /// Shortest path source -> target by following parents: source first, target last; {source} when
  /// target == source; empty when target is unreachable. @throw std::out_of_range when target is outside the grid.
  std::vector<VertexId> pathTo(VertexId target) const;
};

/// BFS from `source` (distances and parents). O(|V| + |E|).
/// @throw std::invalid_argument if `source` is not a vertex (free cell) of `graph`.
ShortestPathTree bfsTree(const NavigationGraph& graph, VertexId source);

/// BFS distances only from `source`, indexed by cell id, kUnreachable for blocked/unreachable cells.
/// @throw std::invalid_argument if `source` is not a vertex of `graph`.
std::vector<int> bfsDistances(const NavigationGraph& graph, VertexId source);

}  // namespace swarm_coverage
