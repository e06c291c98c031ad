/// @file coverage_tracker.h
/// The coverage monitor's bookkeeping (src/ros/coverage_monitor_node.cpp), ROS-free: rebuilds each robot's
/// walk from the count updates on updateLRTACount (thesis Fig. 3.1) and keeps the true visit counts (eq. 5.1).
/// The lower bound the monitor reports is onlineLowerBound (online_lower_bound.h).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/online/count_map.h"

namespace swarm_coverage {

/// Robots' walks from their count updates. Robot i's walk is its start, then the `to` of each of its updates
/// in seq order (every update of the four online algorithms is one move from -> to). Starts count as visits.
///
/// Updates may arrive late, twice or out of order: an update whose seq is the robot's next one is applied
/// (then any buffered successors); a later one is buffered until the gap is filled; an earlier one is a
/// duplicate. An update that does not continue the walk (from != the walk's last vertex, or `to` not a
/// neighbour of `from`) is rejected: its seq is consumed but the walk is not extended.
class CoverageTracker {
 public:
  /// What add() did with an update.
  enum class Outcome { kApplied, kBuffered, kDuplicate, kRejected };

  /// @param graph must outlive the tracker; @param starts one per robot (each a vertex); min_visits >= 1.
  /// @throw std::invalid_argument for a start that is not a vertex, no robots, or min_visits < 1.
  CoverageTracker(const NavigationGraph& graph, std::vector<VertexId> starts, int min_visits);

  /// Takes one update; `why` (optional) receives the reason of a kRejected.
  Outcome add(const CountUpdate& update, std::string* why = nullptr);

  int robotCount() const { return static_cast<int>(paths_.size()); }
  /// Each robot's walk so far (start first).
  const std::vector<Path>& paths() const { return paths_; }
  /// True visit count per cell id (starts included).
  const std::vector<int>& visits() const { return visits_; }
  /// Free vertices visited at least min_visits times.
  int coveredCount() const { return covered_; }
  /// coveredCount() / |V| (1 for an empty graph).
  double coverageFraction() const;
  /// Every free vertex visited at least min_visits times.
  bool complete() const { return covered_ == graph_.vertexCount(); }
  /// Updates waiting for an earlier seq of their robot.
  int bufferedCount() const;
  int rejectedCount() const { return rejected_; }
  int duplicateCount() const { return duplicates_; }

 private:
  Outcome applyInOrder(const CountUpdate& update, std::string* why);

  const NavigationGraph& graph_;
  int min_visits_;
  std::vector<Path> paths_;
  std::vector<int> visits_;
  int covered_ = 0;
  std::vector<std::uint32_t> last_seq_;                        // per robot: the highest seq consumed in order
  std::vector<std::map<std::uint32_t, CountUpdate>> pending_;  // per robot: buffered later updates
  int rejected_ = 0;
  int duplicates_ = 0;
};

}  // namespace swarm_coverage
