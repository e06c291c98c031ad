#include "swarm_coverage/offline/shortest_path_source.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "swarm_coverage/core/bfs_distances.h"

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

AllPairsPaths::AllPairsPaths(const NavigationGraph& graph) : graph_(graph), n_(graph.vertexCount()) {
  if (graph.vertexCount() > FloydWarshall::kMaxVertices) {
    throw std::invalid_argument("AllPairsPaths: " + std::to_string(graph.vertexCount()) +
                                " vertices exceed the dense-matrix limit of " +
                                std::to_string(FloydWarshall::kMaxVertices));
  }
  dist_.assign(n_ * n_, -1);
  for (std::size_t i = 0; i < n_; ++i) {
    const std::vector<int> row = bfsDistances(graph, graph.vertices()[i]);
    for (std::size_t j = 0; j < n_; ++j) dist_[i * n_ + j] = row[graph.vertices()[j]];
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
