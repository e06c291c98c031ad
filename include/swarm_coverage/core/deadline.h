/// @file deadline.h
/// Wall-clock budgets of the anytime planners: a stopwatch and an overflow-safe deadline (steady clock).
#pragma once

#include <chrono>
#include <limits>

namespace swarm_coverage {

/// Seconds elapsed since construction (or the last restart()), on the steady clock.
class Stopwatch {
 public:
  using Clock = std::chrono::steady_clock;

  Stopwatch() : start_(Clock::now()) {}
  /// Elapsed time [s].
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  void restart() { start_ = Clock::now(); }

 private:
  Clock::time_point start_;
};

/// A point on the steady clock after which a search stops. A budget too large for the clock (or infinite) means
/// "never" (saturates instead of overflowing); a negative or NaN one means "already passed".
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  /// The deadline `seconds` [s] from now.
  static Deadline after(double seconds) { return Deadline(pointAfter(Clock::now(), seconds)); }
  /// A deadline that never passes.
  static Deadline never() { return Deadline(Clock::time_point::max()); }

  /// True once the clock has reached the deadline.
  bool passed() const { return Clock::now() >= at_; }
  /// Seconds until the deadline [s] (<= 0 once passed; infinity for never()).
  double secondsLeft() const {
    if (at_ == Clock::time_point::max()) return std::numeric_limits<double>::infinity();
    return std::chrono::duration<double>(at_ - Clock::now()).count();
  }
  /// The earlier of this deadline and `seconds` [s] from now.
  Deadline within(double seconds) const {
    const Clock::time_point other = pointAfter(Clock::now(), seconds);
    return Deadline(other < at_ ? other : at_);
  }
  /// The earlier of two deadlines.
  Deadline earliest(const Deadline& other) const { return Deadline(other.at_ < at_ ? other.at_ : at_); }
  Clock::time_point timePoint() const { return at_; }

 private:
  explicit Deadline(Clock::time_point at) : at_(at) {}

  static Clock::time_point pointAfter(Clock::time_point now, double seconds) {
    if (!(seconds > 0.0)) return now;  // negative or NaN
    const double room = std::chrono::duration<double>(Clock::time_point::max() - now).count();
    if (!(seconds < room - 1.0)) return Clock::time_point::max();
    return now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  }

  Clock::time_point at_;
};

}  // namespace swarm_coverage
