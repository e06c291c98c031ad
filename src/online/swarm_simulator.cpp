#include "swarm_coverage/online/swarm_simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

#include "swarm_coverage/online/coverage_agent.h"

namespace swarm_coverage {

namespace {

constexpr std::uint64_t kChannelStream = 0x6A09E667F3BCC909ULL;

void validate(const OnlineCoverageAlgorithm& algorithm, const std::vector<VertexId>& starts,
              const SimulationOptions& o) {
  if (starts.empty()) throw std::invalid_argument("simulateSwarm: no robots");
  for (VertexId s : starts)
    if (!algorithm.graph().isVertex(s))
      throw std::invalid_argument("simulateSwarm: start " + std::to_string(s) + " is not a free cell");
  if (o.min_visits < 1) throw std::invalid_argument("simulateSwarm: min_visits must be >= 1");
  if (o.max_steps < 0) throw std::invalid_argument("simulateSwarm: negative step budget");
  auto probability = [](double p, const char* what) {
    if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument(std::string("simulateSwarm: ") + what + " outside [0, 1]");
  };
  probability(o.loss_probability, "loss_probability");
  probability(o.duplicate_probability, "duplicate_probability");
  if (!(o.message_delay >= 0.0) || !std::isfinite(o.message_delay))
    throw std::invalid_argument("simulateSwarm: message_delay must be >= 0");
  if (!(o.move_time_jitter >= 0.0 && o.move_time_jitter < 1.0))
    throw std::invalid_argument("simulateSwarm: move_time_jitter must be in [0, 1)");
  if (o.mode == SimulationOptions::Mode::kSynchronous && (o.message_delay > 0.0 || o.move_time_jitter > 0.0))
    throw std::invalid_argument("simulateSwarm: delays and jitter need the asynchronous mode");
  for (const RobotFailure& f : o.failures)
    if (f.robot < 0 || f.robot >= static_cast<int>(starts.size()))
      throw std::invalid_argument("simulateSwarm: failure of unknown robot " + std::to_string(f.robot));
}

/// True visits and the count of vertices still below min_visits. The simulator knows the true walks, so it
/// only counts; CoverageTracker (coverage_tracker.h) is the monitor's reconstruction of walks from messages.
class VisitTally {
 public:
  VisitTally(const NavigationGraph& graph, int min_visits)
      : visits_(graph.cellCount(), 0), min_visits_(min_visits), remaining_(graph.vertexCount()) {}
  /// Counts a visit; true when coverage became complete with it.
  bool visit(VertexId v) {
    if (++visits_[v] == min_visits_) --remaining_;
    return remaining_ == 0;
  }
  bool complete() const { return remaining_ == 0; }
  std::vector<int>& visits() { return visits_; }

 private:
  std::vector<int> visits_;
  int min_visits_;
  int remaining_;
};

std::vector<double> failureTimes(int robots, const std::vector<RobotFailure>& failures) {
  std::vector<double> at(robots, std::numeric_limits<double>::infinity());
  for (const RobotFailure& f : failures) at[f.robot] = std::min(at[f.robot], f.at);
  return at;
}

/// Synchronous mode with one shared count map (perfect channel): the hot loop, O(degree) per move.
void runSharedSynchronous(const OnlineCoverageAlgorithm& algorithm, const std::vector<VertexId>& starts,
                          const SimulationOptions& o, VisitTally* tally, SimulationResult* result) {
  const int robots = static_cast<int>(starts.size());
  CountMap shared = algorithm.makeCountMap();
  shared.countStarts(starts);
  std::vector<RandomTieBreaker> ties;
  ties.reserve(robots);
  for (int r = 0; r < robots; ++r) ties.emplace_back(robotSeed(o.seed, r));
  std::vector<VertexId> position(starts);
  std::vector<std::uint32_t> seq(robots, 1);
  const std::vector<double> fail_at = failureTimes(robots, o.failures);
  bool done = tally->complete();
  long long step = 0;
  CountUpdate u;
  for (; !done && step < o.max_steps; ++step) {
    bool moved = false;
    for (int r = 0; r < robots && !done; ++r) {
      if (static_cast<double>(step) >= fail_at[r]) continue;
      if (!algorithm.decide(shared, position[r], r, seq[r], ties[r], &u)) continue;
      ++seq[r];
      shared.apply(u);
      algorithm.prefetch(shared, u.to);  // for this robot's next choice, one round ahead
      position[r] = u.to;
      result->paths[r].push_back(u.to);
      ++result->moves;
      moved = true;
      done = tally->visit(u.to);
    }
    if (!moved) break;
  }
  result->steps = step;
  result->time = static_cast<double>(step);
  result->messages_sent = result->moves;
  result->deliveries = result->moves * (robots - 1);
  result->robot_view_visits = shared.visitCounts();
}

/// Delivers `u` from its sender to every other working robot through the lossy, duplicating channel.
template <typename Deliver>
void broadcast(const CountUpdate& u, int robots, const std::vector<bool>& working, const SimulationOptions& o,
               SeededRandom* channel, SimulationResult* result, Deliver deliver) {
  for (int r = 0; r < robots; ++r) {
    if (r == u.robot || !working[r]) continue;
    if (channel->bernoulli(o.loss_probability)) {
      ++result->lost;
      continue;
    }
    deliver(r);
    if (channel->bernoulli(o.duplicate_probability)) deliver(r);
  }
}

/// Synchronous mode, one count map per robot.
void runPerRobotSynchronous(const OnlineCoverageAlgorithm& algorithm, const std::vector<VertexId>& starts,
                            const SimulationOptions& o, VisitTally* tally, SimulationResult* result) {
  const int robots = static_cast<int>(starts.size());
  std::vector<CoverageAgent> agents;
  agents.reserve(robots);
  for (int r = 0; r < robots; ++r) {
    agents.emplace_back(algorithm, r, robots, robotSeed(o.seed, r));
    agents.back().reset(starts);
  }
  SeededRandom channel(o.seed ^ kChannelStream);
  std::vector<VertexId> position(starts);
  const std::vector<double> fail_at = failureTimes(robots, o.failures);
  std::vector<bool> working(robots, true);
  bool done = tally->complete();
  long long step = 0;
  CountUpdate u;
  for (; !done && step < o.max_steps; ++step) {
    for (int r = 0; r < robots; ++r) working[r] = static_cast<double>(step) < fail_at[r];
    bool moved = false;
    for (int r = 0; r < robots && !done; ++r) {
      if (!working[r] || !agents[r].chooseNext(position[r], &u)) continue;
      ++result->messages_sent;
      broadcast(u, robots, working, o, &channel, result, [&](int to) {
        ++result->deliveries;
        if (!agents[to].receive(u)) ++result->duplicates_ignored;
      });
      position[r] = u.to;
      result->paths[r].push_back(u.to);
      ++result->moves;
      moved = true;
      done = tally->visit(u.to);
    }
    if (!moved) break;
  }
  result->steps = step;
  result->time = static_cast<double>(step);
  int view = 0;
  while (view + 1 < robots && static_cast<double>(step) >= fail_at[view]) ++view;
  result->robot_view_visits = agents[view].counts().visitCounts();
}

struct Event {
  double time;
  std::uint64_t order;  // creation order: equal times run first-scheduled first
  int robot;            // arrival: the robot; delivery: the recipient
  int message;          // -1 = arrival of `robot`; else index of the delivered update
  bool operator>(const Event& o) const { return time > o.time || (time == o.time && order > o.order); }
};

void runAsynchronous(const OnlineCoverageAlgorithm& algorithm, const std::vector<VertexId>& starts,
                     const SimulationOptions& o, VisitTally* tally, SimulationResult* result) {
  const int robots = static_cast<int>(starts.size());
  std::vector<CoverageAgent> agents;
  agents.reserve(robots);
  for (int r = 0; r < robots; ++r) {
    agents.emplace_back(algorithm, r, robots, robotSeed(o.seed, r));
    agents.back().reset(starts);
  }
  SeededRandom channel(o.seed ^ kChannelStream);
  const std::vector<double> fail_at = failureTimes(robots, o.failures);
  std::vector<VertexId> target(robots, -1);
  std::vector<CountUpdate> messages;
  std::priority_queue<Event, std::vector<Event>, std::greater<Event>> events;
  std::uint64_t order = 0;
  const double budget = static_cast<double>(o.max_steps);
  std::vector<bool> working(robots, true);

  // Robot r, standing at `at` at time t, decides, publishes and starts moving.
  auto decide = [&](int r, VertexId at, double t) {
    CountUpdate u;
    if (t >= fail_at[r] || !agents[r].chooseNext(at, &u)) return;
    ++result->steps;
    ++result->messages_sent;
    const int index = static_cast<int>(messages.size());
    messages.push_back(u);
    for (int q = 0; q < robots; ++q) working[q] = t < fail_at[q];
    broadcast(u, robots, working, o, &channel, result, [&](int to) {
      const double delay = o.message_delay > 0.0 ? 2.0 * o.message_delay * channel.uniform() : 0.0;
      events.push(Event{t + delay, order++, to, index});
    });
    target[r] = u.to;
    const double duration = o.move_time_jitter > 0.0 ? 1.0 + o.move_time_jitter * (2.0 * channel.uniform() - 1.0) : 1.0;
    events.push(Event{t + duration, order++, r, -1});
  };

  if (!tally->complete())
    for (int r = 0; r < robots; ++r) decide(r, starts[r], 0.0);
  while (!tally->complete() && !events.empty()) {
    const Event e = events.top();
    if (e.time > budget) break;
    events.pop();
    result->time = e.time;
    if (e.time >= fail_at[e.robot]) continue;  // a failed robot neither arrives nor listens
    if (e.message >= 0) {
      ++result->deliveries;
      if (!agents[e.robot].receive(messages[e.message])) ++result->duplicates_ignored;
      continue;
    }
    const VertexId at = target[e.robot];
    result->paths[e.robot].push_back(at);
    ++result->moves;
    if (tally->visit(at)) break;
    decide(e.robot, at, e.time);
  }
  int view = 0;
  while (view + 1 < robots && result->time >= fail_at[view]) ++view;
  result->robot_view_visits = agents[view].counts().visitCounts();
}

}  // namespace

SimulationResult simulateSwarm(const OnlineCoverageAlgorithm& algorithm, const std::vector<VertexId>& starts,
                               const SimulationOptions& options) {
  validate(algorithm, starts, options);
  const NavigationGraph& graph = algorithm.graph();
  VisitTally tally(graph, options.min_visits);
  SimulationResult result;
  result.paths.resize(starts.size());
  for (std::size_t r = 0; r < starts.size(); ++r) {
    result.paths[r].push_back(starts[r]);
    tally.visit(starts[r]);
  }
  if (options.mode == SimulationOptions::Mode::kAsynchronous) {
    runAsynchronous(algorithm, starts, options, &tally, &result);
  } else if (options.shared_view && options.loss_probability == 0.0 && options.duplicate_probability == 0.0) {
    runSharedSynchronous(algorithm, starts, options, &tally, &result);
  } else {
    runPerRobotSynchronous(algorithm, starts, options, &tally, &result);
  }
  result.complete = tally.complete();
  result.visits.swap(tally.visits());
  return result;
}

}  // namespace swarm_coverage
