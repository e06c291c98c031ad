#include "swarm_coverage/core/navigation_graph.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace swarm_coverage {

NavigationGraph::NavigationGraph(GridMap map) : map_(std::move(map)) {
  const int cells = map_.cellCount();
  const int width = map_.width();
  dense_index_.assign(cells, -1);
  for (VertexId id = 0; id < cells; ++id) {
    if (map_.isFree(id)) {
      dense_index_[id] = static_cast<int>(vertices_.size());
      vertices_.push_back(id);
    }
  }
  offsets_.assign(cells + 1, 0);
  adjacency_.reserve(4 * vertices_.size());
  for (VertexId id = 0; id < cells; ++id) {
    offsets_[id] = static_cast<int>(adjacency_.size());
    if (dense_index_[id] < 0) continue;
    const int row = map_.rowOf(id);
    const int col = map_.colOf(id);
    // Increasing id order: up, left, right, down.
    if (row > 0 && dense_index_[id - width] >= 0) adjacency_.push_back(id - width);
    if (col > 0 && dense_index_[id - 1] >= 0) adjacency_.push_back(id - 1);
    if (col + 1 < width && dense_index_[id + 1] >= 0) adjacency_.push_back(id + 1);
    if (row + 1 < map_.height() && dense_index_[id + width] >= 0) adjacency_.push_back(id + width);
  }
  offsets_[cells] = static_cast<int>(adjacency_.size());
}

VertexRange NavigationGraph::neighbours(VertexId id) const {
  if (!map_.contains(id)) throw std::out_of_range("NavigationGraph: vertex id outside the grid");
  const VertexId* base = adjacency_.data();
  return VertexRange(base + offsets_[id], base + offsets_[id + 1]);
}

bool NavigationGraph::adjacent(VertexId u, VertexId v) const {
  if (!isVertex(u) || !isVertex(v)) return false;
  const VertexRange n = neighbours(u);
  return std::find(n.begin(), n.end(), v) != n.end();
}

int NavigationGraph::minDegree() const {
  if (vertices_.empty()) return 0;
  int best = 4;
  for (VertexId v : vertices_) best = std::min(best, degree(v));
  return best;
}

int NavigationGraph::maxDegree() const {
  int best = 0;
  for (VertexId v : vertices_) best = std::max(best, degree(v));
  return best;
}

Components NavigationGraph::components() const {
  Components result;
  result.label.assign(cellCount(), -1);
  std::vector<VertexId> queue;
  queue.reserve(vertices_.size());
  for (VertexId seed : vertices_) {
    if (result.label[seed] >= 0) continue;
    const int component = result.count();
    result.size.push_back(0);
    queue.clear();
    queue.push_back(seed);
    result.label[seed] = component;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      ++result.size[component];
      for (VertexId next : neighbours(queue[head])) {
        if (result.label[next] < 0) {
          result.label[next] = component;
          queue.push_back(next);
        }
      }
    }
  }
  return result;
}

std::vector<bool> NavigationGraph::reachableFrom(const std::vector<VertexId>& starts) const {
  std::vector<bool> reached(cellCount(), false);
  std::vector<VertexId> queue;
  for (VertexId s : starts) {
    if (!isVertex(s)) throw std::invalid_argument("NavigationGraph::reachableFrom: start is not a free cell");
    if (!reached[s]) {
      reached[s] = true;
      queue.push_back(s);
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    for (VertexId next : neighbours(queue[head])) {
      if (!reached[next]) {
        reached[next] = true;
        queue.push_back(next);
      }
    }
  }
  return reached;
}

std::string validateStarts(const NavigationGraph& graph, const std::vector<VertexId>& starts, int* unreachable) {
  if (unreachable != nullptr) *unreachable = 0;
  const GridMap& map = graph.map();
  for (VertexId s : starts) {
    std::ostringstream why;
    if (!map.contains(s)) {
      why << "start vertex " << s << " is outside the " << map.height() << "x" << map.width() << " map (ids 0.."
          << map.cellCount() - 1 << ")";
      return why.str();
    }
    if (map.isBlocked(s)) {
      why << "start vertex " << s << " (row " << map.rowOf(s) << ", col " << map.colOf(s) << ") is on an obstacle";
      return why.str();
    }
  }
  if (unreachable != nullptr && !starts.empty()) {
    const std::vector<bool> reached = graph.reachableFrom(starts);
    int missing = 0;
    for (VertexId v : graph.vertices()) missing += reached[v] ? 0 : 1;
    *unreachable = missing;
  }
  return std::string();
}

GridMap blockUnreachable(const NavigationGraph& graph, const std::vector<VertexId>& starts) {
  const std::vector<bool> reached = graph.reachableFrom(starts);
  GridMap result = graph.map();
  for (VertexId v : graph.vertices()) {
    if (!reached[v]) result.setBlocked(v, true);
  }
  return result;
}

}  // namespace swarm_coverage
