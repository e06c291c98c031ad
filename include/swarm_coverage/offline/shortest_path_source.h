/// @file shortest_path_source.h
/// The distances and shortest paths the offline planners consume (thesis §4.5: d_vw and the parent matrix).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "swarm_coverage/core/distance_oracle.h"
#include "swarm_coverage/core/floyd_warshall.h"
#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {

/// Shortest-path distances and walks on a navigation graph, as the offline planners need them.
///
/// The planners only use this interface, so the same planner runs on an all-pairs Floyd–Warshall matrix
/// (thesis Algorithm 7) or on a cache of breadth-first rows for large maps.
class ShortestPathSource {
 public:
  virtual ~ShortestPathSource() = default;
  /// d(from, to) [moves]; -1 when `to` cannot be reached from `from`.
  /// @throw std::out_of_range when an id is not a vertex.
  virtual int distance(VertexId from, VertexId to) const = 0;
  /// One shortest walk from `from` to `to`, both included ({from} when equal).
  /// @throw std::invalid_argument when `to` cannot be reached; std::out_of_range when an id is not a vertex.
  virtual Path shortestPath(VertexId from, VertexId to) const = 0;
};

/// The Floyd–Warshall matrix and parent matrix of thesis Algorithm 7 (§4.5), as the thesis's planner used them.
/// O(|V|^3) to build, two dense |V| x |V| matrices; at most FloydWarshall::kMaxVertices vertices.
/// Keeps a reference to `graph`.
class FloydWarshallPaths : public ShortestPathSource {
 public:
  /// @throw std::invalid_argument when the graph has more than FloydWarshall::kMaxVertices vertices.
  explicit FloydWarshallPaths(const NavigationGraph& graph);
  int distance(VertexId from, VertexId to) const override;
  Path shortestPath(VertexId from, VertexId to) const override;

 private:
  const NavigationGraph& graph_;
  FloydWarshall all_pairs_;
};

/// All-pairs distances by one BFS per vertex in one dense 16-bit matrix (O(|V| |E|) to build, 2 |V|^2 bytes);
/// a shortest walk steps each time to the smallest-id neighbour one move closer to the target.
/// At most FloydWarshall::kMaxVertices vertices. Keeps a reference to `graph`.
class AllPairsPaths : public ShortestPathSource {
 public:
  /// @throw std::invalid_argument when the graph has more than FloydWarshall::kMaxVertices vertices.
  explicit AllPairsPaths(const NavigationGraph& graph);
  int distance(VertexId from, VertexId to) const override;
  Path shortestPath(VertexId from, VertexId to) const override;
  /// The graph the matrix was built on (its dense indices index the matrix).
  const NavigationGraph& graph() const { return graph_; }
  /// d between dense indices (NavigationGraph::denseIndex), unchecked.
  int denseDistance(int from, int to) const {
    const std::uint16_t d = dist_[static_cast<std::size_t>(from) * n_ + to];
    return d == kNoPath ? -1 : d;
  }

 private:
  const NavigationGraph& graph_;
  static constexpr std::uint16_t kNoPath = 0xFFFF;  // distances are < kMaxVertices < 0xFFFF
  std::size_t n_;
  std::vector<std::uint16_t> dist_;  // 2 bytes per pair: half the memory traffic of int
};

/// Distances from BFS rows computed on demand and kept in a bounded LRU cache (core DistanceOracle), for maps
/// too large for a matrix. Not thread-safe (queries fill the cache). Keeps a reference to `graph`.
class OraclePaths : public ShortestPathSource {
 public:
  explicit OraclePaths(const NavigationGraph& graph, std::size_t cache_bytes = DistanceOracle::kDefaultCacheBytes);
  int distance(VertexId from, VertexId to) const override;
  Path shortestPath(VertexId from, VertexId to) const override;

 private:
  mutable DistanceOracle oracle_;
};

}  // namespace swarm_coverage
