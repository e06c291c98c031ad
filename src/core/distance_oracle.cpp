#include "swarm_coverage/core/distance_oracle.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "swarm_coverage/core/floyd_warshall.h"

namespace swarm_coverage {

constexpr std::size_t DistanceOracle::kDefaultCacheBytes;

namespace {

std::size_t rowsFitting(const NavigationGraph& graph, std::size_t bytes) {
  const std::size_t per_row = std::max<std::size_t>(1, graph.vertexCount() * sizeof(std::int32_t));
  return std::max<std::size_t>(1, bytes / per_row);
}

}  // namespace

DistanceOracle::DistanceOracle(const NavigationGraph& graph, std::size_t cache_bytes)
    : DistanceOracle(graph, rowsFitting(graph, cache_bytes), true) {}

DistanceOracle::DistanceOracle(const NavigationGraph& graph, std::size_t rows, bool /*by_rows*/)
    : graph_(&graph), capacity_(rows) {
  slot_.assign(graph.vertexCount(), -1);
}

DistanceOracle DistanceOracle::withRowCapacity(const NavigationGraph& graph, std::size_t rows) {
  if (rows < 1) throw std::invalid_argument("DistanceOracle: the cache must hold at least one row");
  return DistanceOracle(graph, rows, true);
}

std::size_t DistanceOracle::bytesPerRow() const { return graph_->vertexCount() * sizeof(std::int32_t); }

int DistanceOracle::denseOrThrow(VertexId id) const {
  const int dense = graph_->denseIndex(id);
  if (dense < 0) throw std::invalid_argument("DistanceOracle: " + std::to_string(id) + " is not a vertex");
  return dense;
}

void DistanceOracle::computeInto(int dense, std::vector<std::int32_t>* dist) const {
  const NavigationGraph& graph = *graph_;
  dist->assign(graph.vertexCount(), kUnreachable);
  std::vector<VertexId> queue;
  queue.reserve(graph.vertexCount());
  queue.push_back(graph.vertices()[dense]);
  (*dist)[dense] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const VertexId v = queue[head];
    const std::int32_t next_distance = (*dist)[graph.denseIndex(v)] + 1;
    for (VertexId w : graph.neighbours(v)) {
      std::int32_t& d = (*dist)[graph.denseIndex(w)];
      if (d == kUnreachable) {
        d = next_distance;
        queue.push_back(w);
      }
    }
  }
}

void DistanceOracle::unlink(int r) {
  Row& row = rows_[r];
  if (row.newer >= 0)
    rows_[row.newer].older = row.older;
  else
    newest_ = row.older;
  if (row.older >= 0)
    rows_[row.older].newer = row.newer;
  else
    oldest_ = row.newer;
  row.newer = row.older = -1;
}

void DistanceOracle::pushFront(int r) {
  rows_[r].older = newest_;
  rows_[r].newer = -1;
  if (newest_ >= 0) rows_[newest_].newer = r;
  newest_ = r;
  if (oldest_ < 0) oldest_ = r;
}

const DistanceOracle::Row& DistanceOracle::rowOf(int dense) {
  int r = slot_[dense];
  if (r >= 0) {
    ++cache_hits_;
    if (r != newest_) {
      unlink(r);
      pushFront(r);
    }
    return rows_[r];
  }
  ++rows_computed_;
  if (rows_.size() >= capacity_) {
    r = oldest_;  // evict the least recently used row and reuse its storage
    unlink(r);
    slot_[rows_[r].dense] = -1;
  } else {
    r = static_cast<int>(rows_.size());
    rows_.emplace_back();
  }
  rows_[r].dense = dense;
  computeInto(dense, &rows_[r].dist);
  slot_[dense] = r;
  pushFront(r);
  return rows_[r];
}

int DistanceOracle::distance(VertexId u, VertexId v) {
  const int du = denseOrThrow(u);
  const int dv = denseOrThrow(v);
  if (du == dv) return 0;
  if (!isCached(du) && isCached(dv)) return rowOf(dv).dist[du];
  return rowOf(du).dist[dv];
}

std::vector<VertexId> DistanceOracle::path(VertexId u, VertexId v) {
  denseOrThrow(u);
  const int dv = denseOrThrow(v);
  const std::vector<std::int32_t>& to_v = rowOf(dv).dist;
  std::vector<VertexId> path;
  std::int32_t d = to_v[graph_->denseIndex(u)];
  if (d == kUnreachable) return path;
  path.reserve(d + 1);
  path.push_back(u);
  VertexId cur = u;
  while (d > 0) {
    for (VertexId w : graph_->neighbours(cur)) {  // increasing id order: the first match is the smallest id
      if (to_v[graph_->denseIndex(w)] == d - 1) {
        cur = w;
        break;
      }
    }
    --d;
    path.push_back(cur);
  }
  return path;
}

std::vector<std::vector<int>> allPairsDistances(const NavigationGraph& graph) {
  const int n = graph.vertexCount();
  if (n > FloydWarshall::kMaxVertices) {
    throw std::invalid_argument("allPairsDistances: " + std::to_string(n) + " vertices exceed the limit of " +
                                std::to_string(FloydWarshall::kMaxVertices) +
                                " for a dense matrix; use DistanceOracle instead");
  }
  std::vector<std::vector<int>> result(n);
  for (int i = 0; i < n; ++i) {
    const std::vector<int> row = bfsDistances(graph, graph.vertices()[i]);
    result[i].resize(n);
    for (int j = 0; j < n; ++j) result[i][j] = row[graph.vertices()[j]];
  }
  return result;
}

}  // namespace swarm_coverage
