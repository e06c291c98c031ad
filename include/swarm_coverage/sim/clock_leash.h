/// @file clock_leash.h
/// How far sim_clock's /clock may run ahead of the robots (issue 11 item 4), without ROS or clocks: sim_clock
/// advances only to values within `max_lead_s` of every live robot's newest heartbeat stamp, so a robot that the
/// machine starves makes the clock wait instead of falling behind it (which is what made kernelNode declare live
/// robots failed under load). bullet_sim needs none: it lock-steps with the robots (lock_step.h).
#pragma once

#include <limits>
#include <vector>

namespace swarm_coverage {

/// Per robot: the newest heartbeat send stamp [s of ROS time] and when it came [s wall]. A robot silent for
/// `drop_after_s` wall seconds (its node died) no longer holds the clock back, until its next heartbeat.
class ClockLeash {
 public:
  /// @param robots robots that heartbeat (>= 1)
  /// @param max_lead_s how far [s of ROS time] the clock may lead a robot's newest stamp (> 0; it must exceed the
  /// robots' heartbeat period plus one clock step, or the clock stops at every beat)
  /// @param drop_after_s wall silence [s] after which a robot no longer holds the clock (> 0)
  /// @throw std::invalid_argument for bad arguments.
  ClockLeash(int robots, double max_lead_s, double drop_after_s);

  /// The run starts: every robot counts as heard at clock value `clock_s` and wall time `wall_s`.
  void start(double clock_s, double wall_s);
  /// A heartbeat of `robot` sent at `stamp_s` [its ROS time] came at `wall_s`; it holds the clock again if it was
  /// dropped. @throw std::out_of_range for a robot outside 0..robots-1.
  void heard(int robot, double stamp_s, double wall_s);
  /// The largest clock value allowed at `wall_s` (+infinity when no robot holds the clock); first drops the
  /// robots silent for longer than drop_after_s, which newlyDropped() then lists.
  double limit(double wall_s);
  /// The robots dropped by the last limit() call.
  const std::vector<int>& newlyDropped() const { return newly_dropped_; }
  /// Whether `robot` holds the clock back.
  bool holds(int robot) const;
  /// The robot with the oldest stamp among those that hold the clock, -1 if none.
  int slowest() const;

 private:
  struct Robot {
    double stamp_s = 0.0;
    double heard_wall_s = 0.0;
    bool holds = true;
  };
  const Robot& robot(int i) const;

  double max_lead_s_;
  double drop_after_s_;
  std::vector<Robot> robots_;
  std::vector<int> newly_dropped_;
};

}  // namespace swarm_coverage
