#include "swarm_coverage/core/bfs_distances.h"

#include <algorithm>
#include <stdexcept>

namespace swarm_coverage {

namespace {

void checkSource(const NavigationGraph& graph, VertexId source, const char* who) {
  if (!graph.isVertex(source)) {
    throw std::invalid_argument(std::string(who) + ": source " + std::to_string(source) + " is not a free cell");
  }
}

}  // namespace

std::vector<VertexId> ShortestPathTree::pathTo(VertexId target) const {
  if (target < 0 || target >= static_cast<int>(distance.size())) {
    throw std::out_of_range("ShortestPathTree::pathTo: target outside the grid");
  }
  std::vector<VertexId> path;
  if (distance[target] == kUnreachable) return path;
  path.reserve(distance[target] + 1);
  for (VertexId v = target; v != -1; v = parent[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

ShortestPathTree bfsTree(const NavigationGraph& graph, VertexId source) {
  checkSource(graph, source, "bfsTree");
  ShortestPathTree tree;
  tree.source = source;
  tree.distance.assign(graph.cellCount(), kUnreachable);
  tree.parent.assign(graph.cellCount(), -1);
  std::vector<VertexId> queue;
  queue.reserve(graph.vertexCount());
  queue.push_back(source);
  tree.distance[source] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const VertexId v = queue[head];
    for (VertexId w : graph.neighbours(v)) {
      if (tree.distance[w] == kUnreachable) {
        tree.distance[w] = tree.distance[v] + 1;
        tree.parent[w] = v;
        queue.push_back(w);
      }
    }
  }
  return tree;
}

std::vector<int> bfsDistances(const NavigationGraph& graph, VertexId source) {
  checkSource(graph, source, "bfsDistances");
  std::vector<int> distance(graph.cellCount(), kUnreachable);
  std::vector<VertexId> queue;
  queue.reserve(graph.vertexCount());
  queue.push_back(source);
  distance[source] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const VertexId v = queue[head];
    for (VertexId w : graph.neighbours(v)) {
      if (distance[w] == kUnreachable) {
        distance[w] = distance[v] + 1;
        queue.push_back(w);
      }
    }
  }
  return distance;
}

}  // namespace swarm_coverage
