#include "swarm_coverage/core/startup_gate.h"

#include <stdexcept>
#include <string>

namespace swarm_coverage {

StartupGate::StartupGate(int robots, double timeout_s, double begin_s) : timeout_s_(timeout_s), begin_s_(begin_s) {
  if (robots < 1) throw std::invalid_argument("StartupGate: robots must be >= 1, not " + std::to_string(robots));
  if (!(timeout_s > 0.0)) throw std::invalid_argument("StartupGate: timeout must be > 0 [s]");
  ready_.assign(static_cast<std::size_t>(robots), false);
  heard_.assign(static_cast<std::size_t>(robots), false);
}

void StartupGate::check(int robot) const {
  if (robot < 0 || robot >= robotCount())
    throw std::out_of_range("StartupGate: robot " + std::to_string(robot) + " outside 0.." +
                            std::to_string(robotCount() - 1));
}

void StartupGate::hear(int robot) {
  check(robot);
  if (state_ == State::kWaiting) heard_[static_cast<std::size_t>(robot)] = true;
}

void StartupGate::announce(int robot) {
  check(robot);
  if (state_ != State::kWaiting || ready_[static_cast<std::size_t>(robot)]) return;
  heard_[static_cast<std::size_t>(robot)] = true;
  ready_[static_cast<std::size_t>(robot)] = true;
  ++ready_count_;
}

bool StartupGate::ready(int robot) const {
  check(robot);
  return ready_[static_cast<std::size_t>(robot)];
}

StartupGate::State StartupGate::poll(double now_s) {
  if (state_ != State::kWaiting) return state_;
  if (ready_count_ == robotCount())
    state_ = State::kOpen;
  else if (now_s - begin_s_ > timeout_s_)
    state_ = State::kTimedOut;
  return state_;
}

std::vector<int> StartupGate::missing() const {
  std::vector<int> out;
  for (int i = 0; i < robotCount(); ++i)
    if (!ready_[static_cast<std::size_t>(i)]) out.push_back(i);
  return out;
}

}  // namespace swarm_coverage

namespace swarm_coverage {

std::vector<int> StartupGate::unheard() const {
  std::vector<int> out;
  for (int i = 0; i < robotCount(); ++i)
    if (!heard_[static_cast<std::size_t>(i)]) out.push_back(i);
  return out;
}

}  // namespace swarm_coverage
