#include "swarm_coverage/online/coverage_tracker.h"

#include <stdexcept>

namespace swarm_coverage {

CoverageTracker::CoverageTracker(const NavigationGraph& graph, std::vector<VertexId> starts, int min_visits)
    : graph_(graph), min_visits_(min_visits), visits_(static_cast<std::size_t>(graph.cellCount()), 0) {
  if (starts.empty()) throw std::invalid_argument("CoverageTracker: no robots");
  if (min_visits < 1) throw std::invalid_argument("CoverageTracker: min_visits must be at least 1");
  for (VertexId s : starts) {
    if (!graph.isVertex(s))
      throw std::invalid_argument("CoverageTracker: start " + std::to_string(s) + " is not a vertex");
    paths_.push_back(Path{s});
    if (++visits_[s] == min_visits_) ++covered_;
  }
  last_seq_.assign(starts.size(), 0);
  pending_.resize(starts.size());
}

double CoverageTracker::coverageFraction() const {
  return graph_.vertexCount() == 0 ? 1.0 : static_cast<double>(covered_) / graph_.vertexCount();
}

int CoverageTracker::bufferedCount() const {
  std::size_t n = 0;
  for (const auto& p : pending_) n += p.size();
  return static_cast<int>(n);
}

CoverageTracker::Outcome CoverageTracker::add(const CountUpdate& update, std::string* why) {
  if (update.robot < 0 || update.robot >= robotCount()) {
    ++rejected_;
    if (why) *why = "robot id " + std::to_string(update.robot) + " outside 0.." + std::to_string(robotCount() - 1);
    return Outcome::kRejected;
  }
  if (update.seq == 0) {
    ++rejected_;
    if (why) *why = "seq 0 (sequence numbers start at 1)";
    return Outcome::kRejected;
  }
  const auto r = static_cast<std::size_t>(update.robot);
  if (update.seq <= last_seq_[r] || pending_[r].count(update.seq) != 0) {
    ++duplicates_;
    return Outcome::kDuplicate;
  }
  if (update.seq != last_seq_[r] + 1) {
    pending_[r].emplace(update.seq, update);
    return Outcome::kBuffered;
  }
  const Outcome outcome = applyInOrder(update, why);
  // Drain the successors that were waiting for this one (their rejections are counted, not reported).
  auto& waiting = pending_[r];
  while (!waiting.empty() && waiting.begin()->first == last_seq_[r] + 1) {
    const CountUpdate next = waiting.begin()->second;
    waiting.erase(waiting.begin());
    applyInOrder(next, nullptr);
  }
  return outcome;
}

CoverageTracker::Outcome CoverageTracker::applyInOrder(const CountUpdate& update, std::string* why) {
  const auto r = static_cast<std::size_t>(update.robot);
  last_seq_[r] = update.seq;
  Path& path = paths_[r];
  if (update.from != path.back() || !graph_.adjacent(update.from, update.to)) {
    ++rejected_;
    if (why)
      *why = "update " + std::to_string(update.seq) + " of robot " + std::to_string(update.robot) + " moves " +
             std::to_string(update.from) + " -> " + std::to_string(update.to) + " but the robot is at " +
             std::to_string(path.back()) +
             (graph_.adjacent(update.from, update.to) ? "" : " (not a move to a neighbour)");
    return Outcome::kRejected;
  }
  path.push_back(update.to);
  if (++visits_[update.to] == min_visits_) ++covered_;
  return Outcome::kApplied;
}

}  // namespace swarm_coverage
