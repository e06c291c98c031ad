/// @file swarm_simulator.h
/// A discrete simulator of a swarm running an online coverage algorithm on the navigation graph
/// (thesis ch. 3 and 5): robots, their count-map copies and the updateLRTACount channel, without ROS.
#pragma once

#include <cstdint>
#include <vector>

#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/online/online_algorithm.h"

namespace swarm_coverage {

/// Robot `robot` stops for good at `at` (a step index in synchronous mode, a time in asynchronous mode):
/// it makes no further decision and sends nothing more; a move in progress is not completed.
struct RobotFailure {
  int robot = 0;
  double at = 0.0;
};

/// How the simulation runs. Defaults: synchronous, perfect channel.
struct SimulationOptions {
  enum class Mode {
    /// Steps 0, 1, ...: in each step every working robot, in increasing id order, decides from its own copy
    /// and moves one edge. Its update is delivered to every other robot at once (before the next robot
    /// decides) unless lost. The run ends right after the move that completes coverage, so later robots of
    /// that step do not move.
    kSynchronous,
    /// Event-driven in continuous time [moves]: a move takes 1 +- move_time_jitter, every delivery of an
    /// update to another robot is delayed by U[0, 2 message_delay] and may be lost or duplicated; events at
    /// equal times run in the order they were scheduled. All robots decide at t = 0 in id order.
    kAsynchronous,
  };
  Mode mode = Mode::kSynchronous;
  int min_visits = 1;                  ///< coverage target c of eq. 5.1 (>= 1)
  long long max_steps = 10000000;      ///< budget: steps (synchronous) or time units (asynchronous)
  std::uint64_t seed = 1;              ///< everything random derives from it (tie-breaking: robotSeed)
  double move_time_jitter = 0.0;       ///< asynchronous: a move lasts U[1 - j, 1 + j] time units, 0 <= j < 1
  double message_delay = 0.0;          ///< asynchronous: mean delivery delay [time units], >= 0
  double loss_probability = 0.0;       ///< each delivery to another robot is lost with this probability
  double duplicate_probability = 0.0;  ///< each delivery is followed by a second copy with this probability
  std::vector<RobotFailure> failures;
  /// Synchronous mode with a perfect channel (no loss) only: keep one count map that all robots read, which
  /// equals every robot's own copy there and makes a step O(degree) instead of O(robots). Off = one copy per
  /// robot (same paths, slower; used to check the equivalence).
  bool shared_view = true;
};

/// What a run produced.
struct SimulationResult {
  std::vector<Path> paths;           ///< per robot, its start first
  std::vector<int> visits;           ///< true visit count per cell id (each start counts once)
  bool complete = false;             ///< every vertex visited >= min_visits times (eq. 5.1)
  long long steps = 0;               ///< synchronous: steps begun; asynchronous: decisions taken
  double time = 0.0;                 ///< asynchronous: time of the last event; synchronous: = steps
  long long moves = 0;               ///< robot moves made (sum of path lengths)
  long long messages_sent = 0;       ///< updates published
  long long deliveries = 0;          ///< copies handed to other robots (duplicates included)
  long long lost = 0;                ///< copies lost
  long long duplicates_ignored = 0;  ///< copies a robot's filter rejected
  /// The count map of the shared view (shared_view mode) or of the lowest-id working robot.
  std::vector<int> robot_view_visits;
};

/// Runs `algorithm` with one robot per entry of `starts` until coverage is complete (eq. 5.1 with
/// options.min_visits, judged on the true visits), the budget is used up, or no robot can move.
/// Deterministic: same inputs and seed, same result.
/// @throw std::invalid_argument for no robots, a start that is not a vertex, min_visits < 1, a failure of an
/// unknown robot, or option values out of range (probabilities outside [0, 1], negative delay, jitter
/// outside [0, 1), a delay or jitter in synchronous mode).
SimulationResult simulateSwarm(const OnlineCoverageAlgorithm& algorithm, const std::vector<VertexId>& starts,
                               const SimulationOptions& options = {});

}  // namespace swarm_coverage
