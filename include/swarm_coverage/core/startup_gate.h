/// @file startup_gate.h
/// The startup gate of a run (issue 11 item 1), without ROS or clocks: which robots have announced themselves
/// ready, and whether waiting for the others has lasted too long. The run's required node (coverage_monitor
/// online, kernelNode offline) holds one and starts the run (the clock) only when it opens.
#pragma once

#include <vector>

namespace swarm_coverage {

/// Waits for `robots` announcements. Open once every robot has announced itself (then for good: a robot that
/// fails later is the failure detector's business); timed out when it is still waiting `timeout_s` after the
/// time given at construction. Times are seconds of one clock of the caller's choice (the nodes pass wall time).
class StartupGate {
 public:
  enum class State { kWaiting, kOpen, kTimedOut };

  /// @param robots robots to wait for (>= 1)
  /// @param timeout_s how long to wait [s] (> 0)
  /// @param begin_s when the wait began [s]
  /// @throw std::invalid_argument for robots < 1 or timeout_s not > 0.
  StartupGate(int robots, double timeout_s, double begin_s);

  /// Robot `robot` is ready (repeats are harmless); it is also heard. Ignored once the gate has opened or timed out.
  /// @throw std::out_of_range for a robot outside 0..robots-1.
  void announce(int robot);
  /// Robot `robot` is up but not ready yet (e.g. still waiting for its peers). Ignored once the gate has opened or
  /// timed out. @throw std::out_of_range for a robot outside 0..robots-1.
  void hear(int robot);
  /// The state at `now_s` [s]. kOpen and kTimedOut are final: once returned, every later call returns the same.
  State poll(double now_s);
  State state() const { return state_; }
  int robotCount() const { return static_cast<int>(ready_.size()); }
  int readyCount() const { return ready_count_; }
  bool ready(int robot) const;
  /// The robots that have not announced themselves, in id order.
  std::vector<int> missing() const;
  /// The robots never heard at all (neither hear() nor announce()), in id order: their nodes never came up.
  std::vector<int> unheard() const;

 private:
  void check(int robot) const;
  std::vector<bool> heard_;
  std::vector<bool> ready_;
  int ready_count_ = 0;
  double timeout_s_;
  double begin_s_;
  State state_ = State::kWaiting;
};

}  // namespace swarm_coverage
