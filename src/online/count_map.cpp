#include "swarm_coverage/online/count_map.h"

#include <stdexcept>
#include <string>

namespace swarm_coverage {

EdgeIndex::EdgeIndex(const NavigationGraph& graph) {
  const int cells = graph.cellCount();
  offsets_.assign(cells + 1, 0);
  for (VertexId v = 0; v < cells; ++v) offsets_[v + 1] = offsets_[v] + graph.degree(v);
  targets_.reserve(offsets_.back());
  slots_.assign(4 * static_cast<std::size_t>(cells), -1);
  for (VertexId v = 0; v < cells; ++v) {
    const VertexRange nbrs = graph.neighbours(v);
    if (nbrs.size() > 4) throw std::invalid_argument("EdgeIndex: vertex degree above 4");
    for (int i = 0; i < nbrs.size(); ++i) {
      targets_.push_back(nbrs[i]);
      slots_[4 * static_cast<std::size_t>(v) + i] = nbrs[i];
    }
  }
}

int EdgeIndex::offset(VertexId v) const {
  if (v < 0 || v >= cellCount()) throw std::out_of_range("EdgeIndex: cell id " + std::to_string(v) + " outside grid");
  return offsets_[v];
}

int EdgeIndex::edgeId(VertexId from, VertexId to) const {
  if (from < 0 || from >= cellCount()) return -1;
  for (int e = offsets_[from]; e < offsets_[from + 1]; ++e)
    if (targets_[e] == to) return e;
  return -1;
}

CountMap::CountMap(std::shared_ptr<const EdgeIndex> index, CountFields fields)
    : index_(std::move(index)), fields_(fields) {
  if (!index_) throw std::invalid_argument("CountMap: null edge index");
  const std::size_t cells = static_cast<std::size_t>(index_->cellCount());
  visits_.assign(cells, 0);
  if (fields_.lrta) lrta_.assign(cells, 0);
  if (fields_.departures) departures_.assign(cells, 0);
  if (fields_.edges) edges_.assign(static_cast<std::size_t>(index_->directedEdgeCount()), 0);
}

void CountMap::countStarts(const std::vector<VertexId>& starts) {
  for (VertexId s : starts) {
    if (s < 0 || s >= index_->cellCount())
      throw std::out_of_range("CountMap: start " + std::to_string(s) + " outside grid");
    ++visits_[s];
  }
}

void CountMap::apply(const CountUpdate& u) {
  const int cells = index_->cellCount();
  if (u.from < 0 || u.from >= cells || u.to < 0 || u.to >= cells)
    throw std::out_of_range("CountMap: update " + std::to_string(u.from) + "->" + std::to_string(u.to) +
                            " outside grid");
  visits_[u.to] += u.visit_increment;
  if (u.edge_increment != 0) {
    if (!fields_.edges) throw std::invalid_argument("CountMap: update changes edge counts, which this map lacks");
    const int e = index_->edgeId(u.from, u.to);
    if (e < 0)
      throw std::invalid_argument("CountMap: edge count update of non-adjacent " + std::to_string(u.from) + "->" +
                                  std::to_string(u.to));
    edges_[e] += u.edge_increment;
  }
  if (u.departure_increment != 0) {
    if (!fields_.departures) throw std::invalid_argument("CountMap: update changes departures, which this map lacks");
    departures_[u.from] += u.departure_increment;
  }
  if (u.lrta_value >= 0) {
    if (!fields_.lrta) throw std::invalid_argument("CountMap: update carries an LRTA value, which this map lacks");
    if (u.lrta_value > lrta_[u.from]) lrta_[u.from] = u.lrta_value;
  }
}

UpdateFilter::UpdateFilter(int robot_count) {
  if (robot_count < 0) throw std::invalid_argument("UpdateFilter: negative robot count");
  highest_.assign(robot_count, 0);
  window_.assign(robot_count, 0);
}

bool UpdateFilter::accept(int robot, std::uint32_t seq) {
  if (robot < 0 || robot >= robotCount())
    throw std::out_of_range("UpdateFilter: robot id " + std::to_string(robot) + " outside 0.." +
                            std::to_string(robotCount() - 1));
  if (seq == 0) throw std::invalid_argument("UpdateFilter: sequence numbers start at 1");
  std::uint32_t& high = highest_[robot];
  std::uint64_t& window = window_[robot];
  if (seq > high) {
    const std::uint32_t shift = seq - high;
    // The old highest becomes bit shift-1; bits shifted beyond the window are forgotten.
    if (high == 0) {
      window = 0;
    } else if (shift > kWindow) {
      window = 0;
    } else {
      window = (shift == kWindow ? 0 : (window << shift)) | (std::uint64_t{1} << (shift - 1));
    }
    high = seq;
    return true;
  }
  if (seq == high) return false;
  const std::uint32_t age = high - seq;  // >= 1
  if (age > kWindow) return false;
  const std::uint64_t bit = std::uint64_t{1} << (age - 1);
  if (window & bit) return false;
  window |= bit;
  return true;
}

}  // namespace swarm_coverage
