// `coverage plan` (offline coverage planning, thesis ch. 4) and `coverage robots` (the best robot count,
// thesis §5.2, eqs. 5.2-5.3). Their shared options live in planning_options.h.
#include <chrono>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cli_args.h"
#include "commands.h"
#include "coverage_problem.h"
#include "planning_options.h"
#include "swarm_coverage/core/atomic_file.h"
#include "swarm_coverage/core/coverage_report.h"
#include "swarm_coverage/core/json_writer.h"
#include "swarm_coverage/offline/coverage_planner.h"
#include "swarm_coverage/offline/robot_count.h"

namespace swarm_coverage {
namespace tools {

namespace {

constexpr double kPlanTimeLimit = 5.0;       // [s], PlannerOptions' default
constexpr double kRobotsTimeLimit = 1.0;     // [s] per plan of the sweep
constexpr long kMaxPlanSteps = 1000000000L;  // --max-steps' largest value (far beyond any budget)

/// The options of `coverage plan`, in --help order.
std::vector<CommandOption> planOptions() {
  return planningOptions(StartOptions::kPerRobot, kPlanTimeLimit,
                         {{"--robots", "N", "number of robots (1.." + std::to_string(kMaxRobots) + ")"},
                          {"--max-steps", "K",
                           "cap on the steps of improved's anytime search, or on partition's anytime\n"
                           "cycles (0.." +
                               std::to_string(kMaxPlanSteps) +
                               ", default: none); with a --time-limit long enough for K\n"
                               "steps the plan depends only on --seed and K, on any machine"},
                          {"--out", "PLAN.json", "output file (written only on success)"}});
}

/// The options of `coverage robots`, in --help order.
std::vector<CommandOption> robotsOptions() {
  return planningOptions(
      StartOptions::kShared, kRobotsTimeLimit,
      {{"--max-robots", "N",
        "largest robot count (1.." + std::to_string(kMaxRobots) + "); plans N times, --time-limit each"},
       {"--weights", "L1,L2,L3", "lambda weights (default 1,0.5,0.1; the thesis gives only their order)"}});
}

}  // namespace

std::string planUsage() {
  return "usage: coverage plan --map MAP --robots N [--start V | --starts V1,V2,.. | --spread-starts]\n"
         "                     [--algorithm NAME] [--time-limit S] [--max-steps K] [--seed S] [--allow-unreachable]\n"
         "                     --out PLAN.json\n"
         "\n"
         "Plans closed coverage walks (each robot returns to its start; thesis ch. 4, min-max VRP) and writes\n"
         "the result JSON with max_length, a proven lower_bound, gap = max_length / lower_bound and the\n"
         "\"timing\" of the distances, the planner and the bound.\n"
         "\n" +
         optionHelp(planOptions()) +
         "\n"
         "Exit codes: 0 ok, 2 bad input (nothing written), 1 internal error.\n";
}

int planCommand(const Arguments& args) {
  const std::string usage = planUsage();
  int robots = 0;
  PlanningOptions o;
  std::string out_path;
  int exit_code = kExitOk;
  const auto read = [&](const ParsedArguments& parsed) {
    requireOperands(parsed, 0, 0, "operands (everything is an option)");
    robots = parseRobotCount(parsed, "--robots");
    o = parsePlanningOptions(parsed, robots, kPlanTimeLimit);
    if (parsed.has("--max-steps")) {
      o.planner.max_steps =
          static_cast<long>(parseInteger("--max-steps", parsed.value("--max-steps"), 0, kMaxPlanSteps));
    }
    if (!parsed.has("--out")) throw UsageError("--out is required");
    out_path = parsed.value("--out");
  };
  if (!readCommandLine(args, optionSpecs(planOptions()), "plan", usage, read, &exit_code)) {
    return exit_code;
  }

  CoverageProblem problem;
  std::string error;
  if (!loadCoverageProblemForCli(o.map_path, robots, o.starts, o.spread_starts, o.allow_unreachable, &problem,
                                 &error)) {
    return reportBadInput(std::cerr, error);
  }
  const NavigationGraph& graph = problem.graph;
  const PlannerAlgorithm algorithm = o.algorithm_given ? o.algorithm : defaultAlgorithm(graph.vertexCount());

  const auto begin = std::chrono::steady_clock::now();
  CoveragePlanResult result;
  try {
    result = planCoverage(graph, problem.starts, algorithm, o.planner);
  } catch (const std::invalid_argument& e) {
    return reportBadInput(std::cerr, o.map_path + ": " + e.what());
  }
  const double runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (result.plan.status != PlanStatus::kComplete) {
    std::cerr << "error: " << algorithmName(algorithm) << " could not complete the coverage: " << result.plan.unvisited
              << " free cells were not reached (the thesis's nearest-neighbour planner "
              << "can get stuck; try another --algorithm)\n";
    return kExitBadInput;
  }

  std::vector<RobotResult> robot_results;
  for (int i = 0; i < robots; ++i) robot_results.push_back(RobotResult{i, problem.starts[i], result.plan.walks[i]});
  CoverageReport report = makeCoverageReport(graph, o.map_path, algorithmName(algorithm), robot_results, 1);
  report.lower_bound = result.lower_bound.value;
  report.lower_bound_kind = result.lower_bound.kind;
  report.runtime_s = runtime;
  if (o.allow_unreachable) addUnreachableCells(&report, problem.unreachable_cells);
  if (!report.complete) {
    std::cerr << "internal error: the plan does not cover every reachable free cell\n";
    return kExitInternalError;
  }
  // null when there is no positive bound (a non-finite number is written as null)
  addExtraField(&report, "gap",
                report.lower_bound > 0 ? static_cast<double>(report.metrics.max_length) / report.lower_bound
                                       : std::numeric_limits<double>::quiet_NaN());
  addExtraField(&report, "time_limit_s", o.planner.time_limit_s);
  addExtraField(&report, "max_steps", static_cast<long long>(o.planner.max_steps));  // -1: no cap
  {
    // Each part of the lower bound (lower_bound.h (a)-(i)); `previous` is the bound without (g)-(i).
    JsonWriter w;
    w.beginObject();
    w.key("counting");
    w.value(result.lower_bound.counting);
    w.key("dead_end");
    w.value(result.lower_bound.dead_end);
    w.key("pendant_bridges");
    w.value(result.lower_bound.pendant_bridges);
    w.key("colour");
    w.value(result.lower_bound.colour);
    w.key("distance");
    w.value(result.lower_bound.distance);
    w.key("reach");
    w.value(result.lower_bound.reach);
    w.key("cut_vertex");
    w.value(result.lower_bound.cut_vertex);
    w.key("cut_revisits");
    w.value(result.lower_bound.cut_revisits);
    w.key("cut_colour");
    w.value(result.lower_bound.cut_colour);
    w.key("reach_revisits");
    w.value(result.lower_bound.reach_revisits);
    w.key("reach_layers");
    w.value(result.lower_bound.reach_layers);
    w.key("previous");
    w.value(result.lower_bound.previous);
    w.endObject();
    report.extra.emplace_back("lower_bound_parts", w.str());
  }
  {
    JsonWriter w;
    w.beginObject();
    w.key("distances_s");
    w.value(result.distances_s);
    w.key("planner_s");
    w.value(result.planner_s);
    w.key("lower_bound_s");
    w.value(result.lower_bound_s);
    w.endObject();
    addExtraJson(&report, "timing", w.str());
  }
  try {
    writeFileAtomically(out_path, toJson(report));
  } catch (const std::runtime_error& e) {
    return reportBadInput(std::cerr, e.what());
  }
  std::cout << algorithmName(algorithm) << ": " << robots << " robots, max_length " << report.metrics.max_length
            << ", lower_bound " << report.lower_bound << ", runtime " << runtime << " s -> " << out_path << "\n";
  return kExitOk;
}

std::string robotsUsage() {
  return "usage: coverage robots --map MAP --max-robots N [--start V] [--algorithm NAME] [--time-limit S]\n"
         "                       [--seed S] [--weights L1,L2,L3] [--allow-unreachable]\n"
         "\n"
         "Plans with 1..N robots sharing one start and prints, per count, max(l_i), sum(l_i), sigma(l_i), the lower\n"
         "bound and the loss L_R = L1 max_N + L2 sum_N + L3 sigma_N of thesis eq. 5.2 (each index divided by its\n"
         "maximum over the sweep), then R_best = argmin L_R (eq. 5.3) and the weights used.\n"
         "\n" +
         optionHelp(robotsOptions()) +
         "\n"
         "Exit codes: 0 ok, 2 bad input, 1 internal error.\n";
}

namespace {

RobotCountWeights parseWeights(const std::string& text) {
  const std::vector<std::string> items = splitList(text);
  if (items.size() != 3) throw UsageError("--weights needs three non-negative numbers L1,L2,L3, got '" + text + "'");
  const double kNoMax = std::numeric_limits<double>::infinity();
  RobotCountWeights weights;
  weights.max_length = parseNumber("--weights", items[0], 0.0, kNoMax);
  weights.total_length = parseNumber("--weights", items[1], 0.0, kNoMax);
  weights.std_length = parseNumber("--weights", items[2], 0.0, kNoMax);
  if (weights.max_length == 0.0 && weights.total_length == 0.0 && weights.std_length == 0.0) {
    throw UsageError("--weights '" + text + "': at least one weight must be positive (all zero make every loss 0)");
  }
  return weights;
}

}  // namespace

int robotsCommand(const Arguments& args) {
  const std::string usage = robotsUsage();
  int max_robots = 0;
  PlanningOptions o;
  RobotCountWeights weights;
  int exit_code = kExitOk;
  const auto read = [&](const ParsedArguments& parsed) {
    requireOperands(parsed, 0, 0, "operands (everything is an option)");
    max_robots = parseRobotCount(parsed, "--max-robots");
    o = parsePlanningOptions(parsed, 1, kRobotsTimeLimit);
    if (parsed.has("--weights")) weights = parseWeights(parsed.value("--weights"));
  };
  if (!readCommandLine(args, optionSpecs(robotsOptions()), "robots", usage, read, &exit_code)) {
    return exit_code;
  }
  CoverageProblem problem;
  std::string error;
  if (!loadCoverageProblemForCli(o.map_path, 1, o.starts, false, o.allow_unreachable, &problem, &error)) {
    return reportBadInput(std::cerr, error);
  }
  const VertexId start = problem.starts.front();
  const PlannerAlgorithm algorithm = o.algorithm_given ? o.algorithm : defaultAlgorithm(problem.graph.vertexCount());
  RobotCountResult result;
  try {
    result = sweepRobotCount(problem.graph, start, max_robots, algorithm, o.planner, weights);
  } catch (const std::invalid_argument& e) {
    return reportBadInput(std::cerr, o.map_path + ": " + e.what());
  }
  std::ostringstream out;
  out << "algorithm: " << algorithmName(algorithm) << ", start " << start << "\n"
      << "robots max_length total_length std_length lower_bound loss\n";
  for (const RobotCountRow& row : result.rows) {
    out << row.robots << " " << row.metrics.max_length << " " << row.metrics.total_length << " "
        << row.metrics.std_length << " " << row.lower_bound << " " << row.loss << "\n";
  }
  out << "weights: " << weights.max_length << " " << weights.total_length << " " << weights.std_length << "\n"
      << "R_best: " << result.best_robots << "\n";
  std::cout << out.str();
  return kExitOk;
}

}  // namespace tools
}  // namespace swarm_coverage
