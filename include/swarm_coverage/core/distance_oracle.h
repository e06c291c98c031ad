/// @file distance_oracle.h
/// All-pairs shortest distances on large unit-cost navigation graphs without O(n^2) memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "swarm_coverage/core/bfs_distances.h"
#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {

/// Shortest distances between any two vertices of a (unit-cost, undirected) NavigationGraph, computed as
/// BFS rows on demand and kept in a bounded least-recently-used cache of rows. A row holds the distances
/// from one vertex to every vertex (one int32 per vertex), so a 50k-vertex city map needs 200 kB per row and
/// the default 256 MB cache holds ~1300 rows.
///
/// distance(u, v) uses the cached row of u or, the graph being undirected, of v; otherwise it computes the
/// row of u. Answers never depend on the cache capacity (capacity 1 gives the same results, only slower).
///
/// Not thread-safe: even the queries modify the cache. Use one oracle per thread. The oracle keeps a
/// reference to `graph`, which must outlive it.
class DistanceOracle {
 public:
  /// Default cache budget [bytes].
  static constexpr std::size_t kDefaultCacheBytes = std::size_t{256} << 20;

  /// An oracle whose cache holds as many rows as fit into `cache_bytes` (at least one row).
  explicit DistanceOracle(const NavigationGraph& graph, std::size_t cache_bytes = kDefaultCacheBytes);

  /// An oracle whose cache holds at most `rows` rows. @throw std::invalid_argument if rows < 1.
  static DistanceOracle withRowCapacity(const NavigationGraph& graph, std::size_t rows);

  /// Moves on a shortest u -> v path, kUnreachable (-1) when v cannot be reached from u.
  /// @throw std::invalid_argument if u or v is not a vertex of the graph.
  int distance(VertexId u, VertexId v);

  /// A shortest path u -> v: u first, v last; {u} when u == v; empty when unreachable. Built from the row of v
  /// (computed if not cached) by stepping from u to the smallest-id neighbour one move closer to v, so the
  /// result does not depend on the cache state. @throw std::invalid_argument if u or v is not a vertex.
  std::vector<VertexId> path(VertexId u, VertexId v);

  /// Maximum number of cached rows.
  std::size_t rowCapacity() const { return capacity_; }
  /// Rows currently cached (<= rowCapacity()).
  std::size_t cachedRows() const { return rows_.size(); }
  /// Bytes one cached row occupies (payload only).
  std::size_t bytesPerRow() const;
  /// Number of BFS rows computed so far (misses, including recomputation after eviction).
  std::uint64_t rowsComputed() const { return rows_computed_; }
  /// Number of row requests answered from the cache.
  std::uint64_t cacheHits() const { return cache_hits_; }
  const NavigationGraph& graph() const { return *graph_; }

 private:
  struct Row {
    int dense = -1;                  // dense index of the row's source
    int newer = -1;                  // LRU list: neighbour towards the most recently used row, -1 at the head
    int older = -1;                  // LRU list: neighbour towards the least recently used row, -1 at the tail
    std::vector<std::int32_t> dist;  // distance per dense index, -1 unreachable
  };

  DistanceOracle(const NavigationGraph& graph, std::size_t rows, bool /*by_rows*/);
  int denseOrThrow(VertexId id) const;
  bool isCached(int dense) const { return slot_[dense] >= 0; }
  const Row& rowOf(int dense);  // makes the row the most recently used one, computing it if needed
  void unlink(int r);
  void pushFront(int r);
  void computeInto(int dense, std::vector<std::int32_t>* dist) const;

  const NavigationGraph* graph_;
  std::size_t capacity_;
  std::vector<Row> rows_;  // cached rows (index-linked LRU list, so the oracle can be copied and moved)
  int newest_ = -1;        // most recently used row
  int oldest_ = -1;        // least recently used row
  std::vector<int> slot_;  // dense index -> index in rows_, -1 when not cached
  std::uint64_t rows_computed_ = 0;
  std::uint64_t cache_hits_ = 0;
};

/// All-pairs distances of a small unit-cost graph by one BFS per vertex: result[i][j] is the number of moves
/// between vertices()[i] and vertices()[j] (dense indices), kUnreachable (-1) when disconnected.
/// @throw std::invalid_argument when the graph has more than FloydWarshall::kMaxVertices (5000) vertices.
std::vector<std::vector<int>> allPairsDistances(const NavigationGraph& graph);

}  // namespace swarm_coverage
