#include "swarm_coverage/offline/shortest_path_source.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace swarm_coverage {
namespace {

void requireVertex(const NavigationGraph& graph, VertexId id) {
  if (!graph.isVertex(id)) throw std::out_of_range("shortest paths: " + std::to_string(id) + " is not a vertex");
}

Path requireReachable(Path path, VertexId from, VertexId to) {
  if (path.empty()) {
    throw std::invalid_argument("shortest paths: " + std::to_string(to) + " cannot be reached from " +
                                std::to_string(from));
  }
  return path;
}

}  // namespace

FloydWarshallPaths::FloydWarshallPaths(const NavigationGraph& graph) : graph_(graph), all_pairs_(graph) {}

int FloydWarshallPaths::distance(VertexId from, VertexId to) const {
  requireVertex(graph_, from);
  requireVertex(graph_, to);
  const double d = all_pairs_.distance(from, to);
  return std::isinf(d) ? -1 : static_cast<int>(std::lround(d));
}

Path FloydWarshallPaths::shortestPath(VertexId from, VertexId to) const {
  requireVertex(graph_, from);
  requireVertex(graph_, to);
  return requireReachable(all_pairs_.path(from, to), from, to);
}

constexpr std::uint16_t AllPairsPaths::kNoPath;

AllPairsPaths::AllPairsPaths(const NavigationGraph& graph) : graph_(graph), n_(graph.vertexCount()) {
  if (graph.vertexCount() > FloydWarshall::kMaxVertices) {
    throw std::invalid_argument("AllPairsPaths: " + std::to_string(graph.vertexCount()) +
                                " vertices exceed the dense-matrix limit of " +
                                std::to_string(FloydWarshall::kMaxVertices));
  }
  // Dense adjacency (CSR over dense indices), then one BFS per vertex written straight into its row: no
  // per-source array over all cells (a region of a large map has few vertices among many cells).
  std::vector<int> offsets{0};
  std::vector<int> adjacency;
  for (VertexId v : graph.vertices()) {
    for (VertexId w : graph.neighbours(v)) adjacency.push_back(graph.denseIndex(w));
    offsets.push_back(static_cast<int>(adjacency.size()));
  }
  dist_.assign(n_ * n_, kNoPath);
  std::vector<int> queue(n_);
  for (std::size_t i = 0; i < n_; ++i) {
    std::uint16_t* row = &dist_[i * n_];
    row[i] = 0;
    queue[0] = static_cast<int>(i);
    std::size_t head = 0;
    std::size_t tail = 1;
    while (head < tail) {
      const int u = queue[head++];
      const std::uint16_t next = static_cast<std::uint16_t>(row[u] + 1);
      for (int k = offsets[u]; k < offsets[u + 1]; ++k) {
        const int w = adjacency[k];
        if (row[w] == kNoPath) {
          row[w] = next;
          queue[tail++] = w;
        }
      }
    }
  }
}

int AllPairsPaths::distance(VertexId from, VertexId to) const {
  const int i = graph_.denseIndex(from);
  const int j = graph_.denseIndex(to);
  if (i < 0 || j < 0) throw std::out_of_range("AllPairsPaths: not a vertex");
  return denseDistance(i, j);
}

Path AllPairsPaths::shortestPath(VertexId from, VertexId to) const {
  int left = distance(from, to);
  if (left < 0) requireReachable({}, from, to);
  const int target = graph_.denseIndex(to);
  Path path{from};
  VertexId at = from;
  while (left > 0) {
    for (VertexId w : graph_.neighbours(at)) {
      if (denseDistance(graph_.denseIndex(w), target) == left - 1) {
        at = w;
        break;
      }
    }
    path.push_back(at);
    --left;
  }
  return path;
}

OraclePaths::OraclePaths(const NavigationGraph& graph, std::size_t cache_bytes) : oracle_(graph, cache_bytes) {}

int OraclePaths::distance(VertexId from, VertexId to) const {
  if (!oracle_.graph().isVertex(from) || !oracle_.graph().isVertex(to)) {
    throw std::out_of_range("OraclePaths: not a vertex");
  }
  return oracle_.distance(from, to);
}

Path OraclePaths::shortestPath(VertexId from, VertexId to) const {
  if (!oracle_.graph().isVertex(from) || !oracle_.graph().isVertex(to)) {
    throw std::out_of_range("OraclePaths: not a vertex");
  }
  return requireReachable(oracle_.path(from, to), from, to);
}

}  // namespace swarm_coverage
