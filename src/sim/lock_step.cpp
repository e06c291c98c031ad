#include "swarm_coverage/sim/lock_step.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace swarm_coverage {

LockStep::LockStep(int robots, int lag, double drop_after) : lag_(lag), drop_after_(drop_after) {
  if (robots < 1) throw std::invalid_argument("LockStep: robots must be at least 1");
  if (lag < 0) throw std::invalid_argument("LockStep: lag must be >= 0");
  if (!(drop_after > 0.0) || !std::isfinite(drop_after))
    throw std::invalid_argument("LockStep: drop_after must be positive");
  const auto n = static_cast<std::size_t>(robots);
  poses_sent_.assign(n, 0);
  targets_received_.assign(n, 0);
  member_.assign(n, false);
  last_answer_.assign(n, 0.0);
}

void LockStep::check(int robot) const {
  if (robot < 0 || robot >= robotCount()) throw std::out_of_range("LockStep: no robot " + std::to_string(robot));
}

void LockStep::posePublished(int robot) {
  check(robot);
  ++poses_sent_[static_cast<std::size_t>(robot)];
}

void LockStep::targetReceived(int robot, double now) {
  check(robot);
  const auto k = static_cast<std::size_t>(robot);
  last_answer_[k] = now;
  if (!member_[k]) {  // it answers the latest pose, and the lock step includes it from now on
    member_[k] = true;
    targets_received_[k] = std::max(targets_received_[k], poses_sent_[k]);
    return;
  }
  ++targets_received_[k];
}

bool LockStep::member(int robot) const {
  check(robot);
  return member_[static_cast<std::size_t>(robot)];
}

bool LockStep::awaiting(int robot) const {
  check(robot);
  const auto k = static_cast<std::size_t>(robot);
  return member_[k] && targets_received_[k] + lag_ < poses_sent_[k];
}

void LockStep::forgive() {
  for (std::size_t k = 0; k < poses_sent_.size(); ++k)
    targets_received_[k] = std::max(targets_received_[k], poses_sent_[k] - lag_);
}

std::vector<LockStep::Late> LockStep::timeOut(double now) {
  std::vector<Late> late;
  for (int i = 0; i < robotCount(); ++i) {
    if (!awaiting(i)) continue;
    const auto k = static_cast<std::size_t>(i);
    const double silent = now - last_answer_[k];
    const bool drop = silent >= drop_after_;
    if (drop)
      member_[k] = false;
    else
      targets_received_[k] = poses_sent_[k] - lag_;  // late: forgive this step, wait again at the next
    late.push_back(Late{i, drop, silent});
  }
  return late;
}

}  // namespace swarm_coverage
