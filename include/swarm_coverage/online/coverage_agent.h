/// @file coverage_agent.h
/// One robot's side of the online coverage protocol (thesis ch. 3, Fig. 3.1): what a ROS node or the swarm
/// simulator runs for each robot.
#pragma once

#include <cstdint>
#include <vector>

#include "swarm_coverage/online/count_map.h"
#include "swarm_coverage/online/online_algorithm.h"
#include "swarm_coverage/online/tie_breaker.h"

namespace swarm_coverage {

/// One robot's side of the online protocol: its id, its message counter, its tie-breaking stream, its own
/// copy of the counts and its duplicate filter. This is what a ROS node wraps: call chooseNext() when the
/// robot has reached a vertex and publish the returned update; call receive() for every message from the
/// topic (its own echo is recognised as a duplicate, since chooseNext already applied it).
class CoverageAgent {
 public:
  /// @param algorithm shared choose operator (must outlive the agent)
  /// @param robot this robot's id in 0..robot_count-1; @param seed tie-breaking seed (see robotSeed)
  /// @throw std::invalid_argument if robot is outside 0..robot_count-1.
  CoverageAgent(const OnlineCoverageAlgorithm& algorithm, int robot, int robot_count, std::uint64_t seed);

  /// Clears the counts, the filter, the message counter and restarts the tie-breaking stream of the seed, then
  /// counts the robots' starts (all robots know all starts, as the launch gives them).
  void reset(const std::vector<VertexId>& starts);
  /// Decides at `current` with the own copy, applies the update to the own copy and returns it in `update`
  /// for publishing. False when `current` has no neighbour.
  bool chooseNext(VertexId current, CountUpdate* update);
  /// Applies a received message unless it is a duplicate (or older than the filter's window).
  /// Returns whether it was applied.
  bool receive(const CountUpdate& update);

  int robot() const { return robot_; }
  const CountMap& counts() const { return counts_; }
  /// True when the own copy has every vertex of the graph visited at least `min_visits` times.
  bool believesCoverageComplete(int min_visits) const;

 private:
  const OnlineCoverageAlgorithm& algorithm_;
  int robot_;
  std::uint32_t next_seq_ = 1;
  std::uint64_t seed_;
  RandomTieBreaker ties_;
  CountMap counts_;
  UpdateFilter filter_;
};

}  // namespace swarm_coverage
