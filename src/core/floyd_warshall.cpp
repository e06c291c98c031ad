#include "swarm_coverage/core/floyd_warshall.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swarm_coverage {

constexpr int FloydWarshall::kMaxVertices;
constexpr double FloydWarshall::kInfinity;

namespace {

void checkSize(std::size_t n) {
  if (n > static_cast<std::size_t>(FloydWarshall::kMaxVertices)) {
    throw std::invalid_argument("FloydWarshall: " + std::to_string(n) + " vertices exceed the limit of " +
                                std::to_string(FloydWarshall::kMaxVertices) +
                                " (dense n x n matrices, O(n^3) time); use DistanceOracle for large unit-cost maps");
  }
}

template <typename Row>
void checkSquare(const std::vector<Row>& costs) {
  checkSize(costs.size());
  for (const Row& row : costs) {
    if (row.size() != costs.size()) throw std::invalid_argument("FloydWarshall: cost matrix is not square");
  }
}

}  // namespace

void FloydWarshall::initialise(int n) {
  n_ = n;
  const std::size_t cells = static_cast<std::size_t>(n) * n;
  dist_.assign(cells, kInfinity);
  parent_.assign(cells, -1);
  for (int i = 0; i < n; ++i) dist_[static_cast<std::size_t>(i) * n + i] = 0.0;
}

FloydWarshall::FloydWarshall(const NavigationGraph& graph) {
  checkSize(graph.vertexCount());
  initialise(graph.vertexCount());
  ids_ = graph.vertices();
  index_of_.assign(graph.cellCount(), -1);
  for (int i = 0; i < n_; ++i) index_of_[ids_[i]] = i;
  for (int i = 0; i < n_; ++i) {
    for (VertexId w : graph.neighbours(ids_[i])) dist_[static_cast<std::size_t>(i) * n_ + index_of_[w]] = 1.0;
  }
  run();
}

FloydWarshall::FloydWarshall(const std::vector<std::vector<double>>& costs) {
  checkSquare(costs);
  initialise(static_cast<int>(costs.size()));
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j < n_; ++j) {
      const double c = costs[i][j];
      if (std::isnan(c) || c < 0.0) throw std::invalid_argument("FloydWarshall: negative or NaN edge cost");
      if (i != j) dist_[static_cast<std::size_t>(i) * n_ + j] = c;
    }
  }
  run();
}

FloydWarshall::FloydWarshall(const std::vector<std::vector<int>>& costs) {
  checkSquare(costs);
  initialise(static_cast<int>(costs.size()));
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j < n_; ++j) {
      if (i != j && costs[i][j] >= 0) dist_[static_cast<std::size_t>(i) * n_ + j] = costs[i][j];
    }
  }
  run();
}

void FloydWarshall::run() {
  const std::size_t n = static_cast<std::size_t>(n_);
  // Algorithm 7, lines 3-11: p_ij = -1 if i == j or d_ij == inf, else i.
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      parent_[i * n + j] = (i == j || dist_[i * n + j] == kInfinity) ? -1 : static_cast<int>(i);
    }
  }
  // Lines 12-22 with k outermost (see the class comment).
  for (std::size_t k = 0; k < n; ++k) {
    const double* row_k = &dist_[k * n];
    const int* parent_k = &parent_[k * n];
    for (std::size_t i = 0; i < n; ++i) {
      const double d_ik = dist_[i * n + k];
      if (d_ik == kInfinity || i == k) continue;
      double* row_i = &dist_[i * n];
      int* parent_i = &parent_[i * n];
      for (std::size_t j = 0; j < n; ++j) {
        const double via = d_ik + row_k[j];
        if (via < row_i[j]) {
          row_i[j] = via;
          parent_i[j] = parent_k[j];
        }
      }
    }
  }
}

int FloydWarshall::indexOf(VertexId id) const {
  int index = -1;
  if (index_of_.empty()) {
    if (id >= 0 && id < n_) index = id;
  } else if (id >= 0 && id < static_cast<int>(index_of_.size())) {
    index = index_of_[id];
  }
  if (index < 0) throw std::invalid_argument("FloydWarshall: " + std::to_string(id) + " is not a vertex");
  return index;
}

double FloydWarshall::distance(VertexId u, VertexId v) const {
  return dist_[static_cast<std::size_t>(indexOf(u)) * n_ + indexOf(v)];
}

VertexId FloydWarshall::parent(VertexId u, VertexId v) const {
  const int p = parent_[static_cast<std::size_t>(indexOf(u)) * n_ + indexOf(v)];
  return (p < 0 || ids_.empty()) ? p : ids_[p];
}

std::vector<VertexId> FloydWarshall::path(VertexId u, VertexId v) const {
  const int i = indexOf(u);
  const int j = indexOf(v);
  std::vector<VertexId> path;
  if (dist_[static_cast<std::size_t>(i) * n_ + j] == kInfinity) return path;
  // Recurse on p_ij ("the vertex right before j"), written as a loop from j back to i.
  for (int cur = j; cur != i; cur = parent_[static_cast<std::size_t>(i) * n_ + cur]) {
    if (cur < 0 || static_cast<int>(path.size()) >= n_) throw std::logic_error("FloydWarshall: broken parent chain");
    path.push_back(cur);
  }
  path.push_back(i);
  std::reverse(path.begin(), path.end());
  if (!ids_.empty()) {
    for (VertexId& p : path) p = ids_[p];
  }
  return path;
}

}  // namespace swarm_coverage
