// The discrete swarm simulator: coverage on the omega maps of thesis ch. 5, faults of §1.2, reproducibility.
#include "swarm_coverage/online/swarm_simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "swarm_coverage/core/random_map.h"
#include "swarm_coverage/online/edge_counting.h"
#include "swarm_coverage/online/lrta.h"
#include "swarm_coverage/online/node_counting.h"
#include "swarm_coverage/online/online_algorithm_factory.h"
#include "swarm_coverage/online/patrol_graph_star.h"
#include "swarm_coverage/online/transition_matrix.h"

namespace swarm_coverage {
namespace {

using Mode = SimulationOptions::Mode;

std::vector<VertexId> firstFree(const NavigationGraph& g, int robots) {
  return std::vector<VertexId>(robots, g.vertices().front());
}

/// Paths are walks from the starts, their visits are the reported visits, and coverage is as claimed.
testing::AssertionResult isConsistentRun(const NavigationGraph& g, const std::vector<VertexId>& starts,
                                         const SimulationResult& r, int min_visits) {
  if (r.paths.size() != starts.size()) return testing::AssertionFailure() << "one path per robot expected";
  long long moves = 0;
  for (std::size_t i = 0; i < r.paths.size(); ++i) {
    if (r.paths[i].empty() || r.paths[i].front() != starts[i])
      return testing::AssertionFailure() << "robot " << i << " does not start at its start";
    const std::string defect = describeWalkDefect(g, r.paths[i]);
    if (!defect.empty()) return testing::AssertionFailure() << "robot " << i << ": " << defect;
    moves += pathLength(r.paths[i]);
  }
  if (moves != r.moves) return testing::AssertionFailure() << "moves " << r.moves << " but paths have " << moves;
  if (countVisits(g, r.paths) != r.visits) return testing::AssertionFailure() << "visits differ from the paths";
  if (isCoverageComplete(g, r.visits, min_visits) != r.complete)
    return testing::AssertionFailure() << "complete flag is wrong";
  return testing::AssertionSuccess();
}

class EveryAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryAlgorithm, CoversEveryOmegaMap) {
  for (int omega = 0; omega <= 3; ++omega) {
    for (int size : {4, 6, 8}) {
      for (std::uint64_t map_seed : {1, 2}) {
        const NavigationGraph g(generateRandomMap(omega, size, size, map_seed));
        ASSERT_EQ(omegaOf(g.map()), omega);
        const auto algorithm = makeOnlineAlgorithm(GetParam(), g);
        for (int min_visits : {1, 2}) {
          SimulationOptions o;
          o.min_visits = min_visits;
          o.seed = map_seed * 10 + min_visits;
          const std::vector<VertexId> starts = firstFree(g, 3);
          const SimulationResult r = simulateSwarm(*algorithm, starts, o);
          EXPECT_TRUE(r.complete) << GetParam() << " omega " << omega << " size " << size << " c " << min_visits;
          EXPECT_TRUE(isConsistentRun(g, starts, r, min_visits));
        }
      }
    }
  }
}

TEST_P(EveryAlgorithm, SharedViewEqualsPerRobotCopies) {
  const NavigationGraph g(generateRandomMap(2, 8, 8, 3));
  const auto algorithm = makeOnlineAlgorithm(GetParam(), g);
  SimulationOptions o;
  o.seed = 5;
  o.min_visits = 2;
  const std::vector<VertexId> starts = {g.vertices()[0], g.vertices()[3], g.vertices()[0]};
  const SimulationResult shared = simulateSwarm(*algorithm, starts, o);
  o.shared_view = false;
  const SimulationResult copies = simulateSwarm(*algorithm, starts, o);
  EXPECT_EQ(shared.paths, copies.paths);
  EXPECT_EQ(shared.robot_view_visits, copies.robot_view_visits);
  EXPECT_EQ(copies.lost, 0);
  EXPECT_EQ(copies.deliveries, 2 * copies.messages_sent);
}

TEST_P(EveryAlgorithm, CompletesUnderThirtyPercentLoss) {
  const NavigationGraph g(generateRandomMap(3, 8, 8, 4));
  const auto algorithm = makeOnlineAlgorithm(GetParam(), g);
  for (Mode mode : {Mode::kSynchronous, Mode::kAsynchronous}) {
    SimulationOptions o;
    o.mode = mode;
    o.loss_probability = 0.3;
    o.seed = 11;
    const std::vector<VertexId> starts = firstFree(g, 3);
    const SimulationResult r = simulateSwarm(*algorithm, starts, o);
    EXPECT_TRUE(r.complete) << GetParam();
    EXPECT_TRUE(isConsistentRun(g, starts, r, 1));
    const long long copies = r.lost + r.deliveries;
    ASSERT_GT(copies, 50);
    EXPECT_NEAR(static_cast<double>(r.lost) / copies, 0.3, 0.15) << GetParam();
  }
}

TEST_P(EveryAlgorithm, CompletesWithOneOfThreeRobotsFailing) {
  const NavigationGraph g(generateRandomMap(2, 8, 8, 5));
  const auto algorithm = makeOnlineAlgorithm(GetParam(), g);
  for (Mode mode : {Mode::kSynchronous, Mode::kAsynchronous}) {
    SimulationOptions o;
    o.mode = mode;
    o.failures = {RobotFailure{1, 4.0}};
    o.seed = 3;
    const std::vector<VertexId> starts = firstFree(g, 3);
    const SimulationResult r = simulateSwarm(*algorithm, starts, o);
    EXPECT_TRUE(r.complete) << GetParam();
    EXPECT_TRUE(isConsistentRun(g, starts, r, 1));
    EXPECT_LE(pathLength(r.paths[1]), 4);  // it stopped
    EXPECT_GT(pathLength(r.paths[0]), 8);  // the others went on
  }
}

TEST_P(EveryAlgorithm, AsynchronousRunWithDelayJitterAndDuplicatesCompletes) {
  const NavigationGraph g(generateRandomMap(1, 8, 8, 6));
  const auto algorithm = makeOnlineAlgorithm(GetParam(), g);
  SimulationOptions o;
  o.mode = Mode::kAsynchronous;
  o.message_delay = 2.0;
  o.move_time_jitter = 0.3;
  o.duplicate_probability = 0.5;
  o.min_visits = 2;
  o.seed = 8;
  const std::vector<VertexId> starts = firstFree(g, 4);
  const SimulationResult r = simulateSwarm(*algorithm, starts, o);
  EXPECT_TRUE(r.complete) << GetParam();
  EXPECT_TRUE(isConsistentRun(g, starts, r, 2));
  EXPECT_GT(r.duplicates_ignored, 0);
  EXPECT_GT(r.time, 10.0);
}

TEST_P(EveryAlgorithm, SameSeedSamePathsDifferentSeedDifferentPaths) {
  const NavigationGraph g(GridMap(8, 8));
  const auto algorithm = makeOnlineAlgorithm(GetParam(), g);
  for (Mode mode : {Mode::kSynchronous, Mode::kAsynchronous}) {
    SimulationOptions o;
    o.mode = mode;
    o.loss_probability = mode == Mode::kAsynchronous ? 0.2 : 0.0;
    const std::vector<VertexId> starts = firstFree(g, 3);
    int differing = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      o.seed = seed;
      const SimulationResult a = simulateSwarm(*algorithm, starts, o);
      const SimulationResult b = simulateSwarm(*algorithm, starts, o);
      EXPECT_EQ(a.paths, b.paths);
      EXPECT_EQ(a.lost, b.lost);
      o.seed = seed + 100;
      differing += simulateSwarm(*algorithm, starts, o).paths != a.paths;
    }
    EXPECT_GE(differing, 9) << GetParam();
  }
}

INSTANTIATE_TEST_CASE_P(AllFour, EveryAlgorithm, ::testing::Values("nc", "lrta", "ec", "pg"));

TEST(SwarmSimulator, LostMessagesLeaveCopiesBelowTheTrueCounts) {
  // Synchronous, 30% loss: a robot's copy counts its own moves and the received ones, never more.
  const NavigationGraph g(generateRandomMap(2, 8, 8, 9));
  NodeCounting nc(g);
  SimulationOptions o;
  o.loss_probability = 0.3;
  o.seed = 2;
  const SimulationResult r = simulateSwarm(nc, firstFree(g, 3), o);
  ASSERT_TRUE(r.complete);
  int below = 0;
  for (VertexId v : g.vertices()) {
    EXPECT_LE(r.robot_view_visits[v], r.visits[v]) << v;
    below += r.robot_view_visits[v] < r.visits[v];
  }
  EXPECT_GT(below, 0);
}

TEST(SwarmSimulator, WithoutDeliveriesEachRobotSeesOnlyItsOwnMoves) {
  // Asynchronous with a delay far beyond the run: robot 0's copy = all starts + its own moves.
  const NavigationGraph g(generateRandomMap(1, 6, 6, 2));
  NodeCounting nc(g);
  SimulationOptions o;
  o.mode = Mode::kAsynchronous;
  o.message_delay = 1e9;
  o.max_steps = 20;
  o.min_visits = 100;
  const SimulationResult r = simulateSwarm(nc, firstFree(g, 2), o);
  int seen = 0;
  for (int c : r.robot_view_visits) seen += c;
  // Each robot has chosen one move more than it completed (the one in progress at the end).
  EXPECT_EQ(seen, 2 + pathLength(r.paths[0]) + 1);
  EXPECT_EQ(r.deliveries, 0);
  EXPECT_EQ(pathLength(r.paths[1]), 20);  // one move per time unit until the budget
}

TEST(SwarmSimulator, NodeCountingSpreadsRobotsLrtaDoesNot) {
  // Thesis §3.2: NC counts the target when choosing, so a second robot on the same vertex avoids it; LRTA*
  // updates only the vertex it stands on, so two robots on the same vertex may pick the same next vertex.
  const NavigationGraph g{GridMap(5, 1)};  // corridor 0-1-2-3-4, both robots at 2
  int nc_same = 0, lrta_same = 0;
  const int runs = 200;
  for (int seed = 0; seed < runs; ++seed) {
    SimulationOptions o;
    o.seed = seed;
    o.max_steps = 1;
    NodeCounting nc(g);
    Lrta lrta(g);
    const SimulationResult a = simulateSwarm(nc, {2, 2}, o);
    const SimulationResult b = simulateSwarm(lrta, {2, 2}, o);
    nc_same += a.paths[0][1] == a.paths[1][1];
    lrta_same += b.paths[0][1] == b.paths[1][1];
  }
  EXPECT_EQ(nc_same, 0);
  EXPECT_NEAR(lrta_same, runs / 2, 35);  // independent fair choices: same with probability 1/2
}

TEST(SwarmSimulator, HonoursMinVisitsAndBudget) {
  const NavigationGraph g(generateRandomMap(2, 6, 6, 1));
  NodeCounting nc(g);
  SimulationOptions o;
  o.min_visits = 3;
  const SimulationResult r = simulateSwarm(nc, firstFree(g, 2), o);
  EXPECT_TRUE(r.complete);
  for (VertexId v : g.vertices()) EXPECT_GE(r.visits[v], 3);
  o.max_steps = 2;
  const SimulationResult short_run = simulateSwarm(nc, firstFree(g, 2), o);
  EXPECT_FALSE(short_run.complete);
  EXPECT_EQ(short_run.steps, 2);
  for (const Path& p : short_run.paths) EXPECT_EQ(pathLength(p), 2);
}

TEST(SwarmSimulator, StopsWhenNoRobotCanMove) {
  GridMap map(3, 1);
  map.setBlocked(0, 1, true);
  const NavigationGraph g(map);  // two isolated vertices, one robot: never complete
  NodeCounting nc(g);
  const SimulationResult r = simulateSwarm(nc, {0}, SimulationOptions{});
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.moves, 0);
  const SimulationResult both = simulateSwarm(nc, {0, 2}, SimulationOptions{});
  EXPECT_TRUE(both.complete);  // each start is a visit
}

TEST(SwarmSimulator, RejectsBadOptions) {
  const NavigationGraph g{GridMap(4, 4)};
  NodeCounting nc(g);
  SimulationOptions o;
  EXPECT_THROW(simulateSwarm(nc, {}, o), std::invalid_argument);
  EXPECT_THROW(simulateSwarm(nc, {16}, o), std::invalid_argument);
  o.loss_probability = 1.5;
  EXPECT_THROW(simulateSwarm(nc, {0}, o), std::invalid_argument);
  o.loss_probability = 0.0;
  o.message_delay = 1.0;  // needs asynchronous mode
  EXPECT_THROW(simulateSwarm(nc, {0}, o), std::invalid_argument);
  o.message_delay = 0.0;
  o.failures = {RobotFailure{3, 1.0}};
  EXPECT_THROW(simulateSwarm(nc, {0}, o), std::invalid_argument);
  o.failures.clear();
  o.min_visits = 0;
  EXPECT_THROW(simulateSwarm(nc, {0}, o), std::invalid_argument);
}

TEST(SwarmSimulator, UniformPatrolGraphStarMakesEdgeCountingsChoices) {
  // With uniform P, Delta p_vj = k_vj / c(v) - 1/deg(v): the same argmin (and ties) as Edge Counting.
  const NavigationGraph g(generateRandomMap(3, 8, 8, 2));
  const PatrolGraphStar pg(g);
  const EdgeCounting ec(g);
  SimulationOptions o;
  o.seed = 4;
  EXPECT_EQ(simulateSwarm(pg, firstFree(g, 3), o).paths, simulateSwarm(ec, firstFree(g, 3), o).paths);
  const PatrolGraphStar optimised(g, optimizeTransitionMatrix(g).p);
  EXPECT_NE(simulateSwarm(optimised, firstFree(g, 3), o).paths, simulateSwarm(ec, firstFree(g, 3), o).paths);
}

double coefficientOfVariation(const NavigationGraph& g, const std::vector<int>& visits) {
  double sum = 0.0, sum2 = 0.0;
  for (VertexId v : g.vertices()) {
    sum += visits[v];
    sum2 += static_cast<double>(visits[v]) * visits[v];
  }
  const double n = g.vertexCount(), mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean)) / mean;
}

TEST(SwarmSimulator, OptimisedPatrolGraphStarVisitsMoreUniformly) {
  // Thesis §3.4, Figs. 3.2-3.5: 5x5 free grid, 3 robots from (2, 0); with the offline phase the visit
  // frequencies are much more uniform than with the uniform P (corners under-visited).
  const NavigationGraph g{GridMap(5, 5)};
  const PatrolGraphStar plain(g);
  const PatrolGraphStar optimised(g, optimizeTransitionMatrix(g).p);
  SimulationOptions o;
  o.max_steps = 3000;
  o.min_visits = 1000000;  // patrol for the whole budget
  const std::vector<VertexId> starts(3, g.map().idOf(2, 0));
  const SimulationResult a = simulateSwarm(plain, starts, o);
  const SimulationResult b = simulateSwarm(optimised, starts, o);
  const double cv_plain = coefficientOfVariation(g, a.visits), cv_opt = coefficientOfVariation(g, b.visits);
  EXPECT_GT(cv_plain, 0.1);
  EXPECT_LT(cv_opt, cv_plain / 3.0) << cv_opt << " vs " << cv_plain;
}

}  // namespace
}  // namespace swarm_coverage
