#include "swarm_coverage/sim/clock_leash.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swarm_coverage {

ClockLeash::ClockLeash(int robots, double max_lead_s, double drop_after_s)
    : max_lead_s_(max_lead_s), drop_after_s_(drop_after_s) {
  if (robots < 1) throw std::invalid_argument("ClockLeash: robots must be >= 1, not " + std::to_string(robots));
  if (!(max_lead_s > 0.0) || !std::isfinite(max_lead_s))
    throw std::invalid_argument("ClockLeash: max lead must be > 0");
  if (!(drop_after_s > 0.0)) throw std::invalid_argument("ClockLeash: drop_after must be > 0 [s]");
  robots_.resize(static_cast<std::size_t>(robots));
}

const ClockLeash::Robot& ClockLeash::robot(int i) const {
  if (i < 0 || i >= static_cast<int>(robots_.size()))
    throw std::out_of_range("ClockLeash: robot " + std::to_string(i) + " out of range");
  return robots_[static_cast<std::size_t>(i)];
}

void ClockLeash::start(double clock_s, double wall_s) {
  for (Robot& r : robots_) {
    r.stamp_s = std::max(r.stamp_s, clock_s);
    r.heard_wall_s = wall_s;
    r.holds = true;
  }
}

void ClockLeash::heard(int i, double stamp_s, double wall_s) {
  robot(i);  // range check
  Robot& r = robots_[static_cast<std::size_t>(i)];
  r.stamp_s = std::max(r.stamp_s, stamp_s);
  r.heard_wall_s = std::max(r.heard_wall_s, wall_s);
  r.holds = true;
}

double ClockLeash::limit(double wall_s) {
  newly_dropped_.clear();
  double limit = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(robots_.size()); ++i) {
    Robot& r = robots_[static_cast<std::size_t>(i)];
    if (!r.holds) continue;
    if (wall_s - r.heard_wall_s > drop_after_s_) {
      r.holds = false;
      newly_dropped_.push_back(i);
      continue;
    }
    limit = std::min(limit, r.stamp_s + max_lead_s_);
  }
  return limit;
}

bool ClockLeash::holds(int i) const { return robot(i).holds; }

int ClockLeash::slowest() const {
  int slowest = -1;
  for (int i = 0; i < static_cast<int>(robots_.size()); ++i) {
    const Robot& r = robots_[static_cast<std::size_t>(i)];
    if (r.holds && (slowest < 0 || r.stamp_s < robots_[static_cast<std::size_t>(slowest)].stamp_s)) slowest = i;
  }
  return slowest;
}

}  // namespace swarm_coverage
