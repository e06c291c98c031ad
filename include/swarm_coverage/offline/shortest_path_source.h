/// @file shortest_path_source.h
/// The distances and shortest paths the offline planners consume (thesis §4.5: d_vw and the parent matrix).
#pragma once

#include "swarm_coverage/core/metrics.h"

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

}  // namespace swarm_coverage
