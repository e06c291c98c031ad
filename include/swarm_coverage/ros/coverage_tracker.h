/// @file coverage_tracker.h
/// The coverage monitor's bookkeeping without ROS: rebuilds each robot's walk from the count updates on
/// updateLRTACount and keeps the true visit counts (thesis eq. 5.1). ROS-free (it could move to src/online).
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
  int minVisits() const { return min_visits_; }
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

/// A lower bound on max_i l_i for online coverage with `min_visits` = c visits from `starts` (N robots):
/// max(ceil((c |V| - N) / N), max_v min_i d(s_i, v)). The first term: the N walks hold sum_i (l_i + 1) vertex
/// occurrences and need c |V| of them; the second: some robot must reach every v. Shortest distances by BFS.
/// @throw std::invalid_argument for a start that is not a vertex or no starts.
int onlineLowerBound(const NavigationGraph& graph, const std::vector<VertexId>& starts, int min_visits);

/// The lower_bound_kind text of onlineLowerBound.
extern const char* const kOnlineLowerBoundKind;

}  // namespace swarm_coverage
