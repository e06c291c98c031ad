// `coverage plan --map MAP --robots N [--start V | --starts V1,.. | --spread-starts] [--algorithm NAME] [--time-limit
// S]
//  [--seed S] [--allow-unreachable] --out PLAN.json`: offline coverage planning (thesis ch. 4).
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cli_args.h"
#include "commands.h"
#include "swarm_coverage/core/atomic_file.h"
#include "swarm_coverage/core/coverage_report.h"
#include "swarm_coverage/core/json_writer.h"
#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/offline/coverage_planner.h"
#include "swarm_coverage/offline/partition_planner.h"
#include "swarm_coverage/offline/robot_count.h"

namespace swarm_coverage {
namespace tools {

namespace {

std::string usage() {
  std::ostringstream text;
  text << "usage: coverage plan --map MAP --robots N [--start V | --starts V1,V2,.. | --spread-starts]\n"
          "                     [--algorithm NAME]"
          " [--time-limit S] [--seed S] [--allow-unreachable] --out PLAN.json\n"
          "\n"
          "Plans closed coverage walks (each robot returns to its start; thesis ch. 4, min-max VRP) and writes\n"
          "the result JSON with max_length, a proven lower_bound and gap = max_length / lower_bound.\n"
          "\n"
          "  --map MAP            map file (any format check-map reads)\n"
          "  --robots N           number of robots (>= 1)\n"
          "  --start V            every robot starts at vertex V (id row*width+col)\n"
          "  --starts V1,..       one start per robot (N values)\n"
          "  --spread-starts      robots start at N well-spread vertices (farthest-point sampling from the\n"
          "                       first cell of the largest component)\n"
          "                       default: every robot at the first free cell in id order\n"
          "  --algorithm NAME     one of:";
  for (const std::string& name : algorithmNames()) text << " " << name;
  text << "\n"
          "                       default: improved up to "
       << kMaxAllPairsVertices
       << " free cells, partition above\n"
          "  --time-limit S       search budget of improved/partition [s] (default 5); building the distances\n"
          "                       and the greedy start come on top (see \"timing\" in the result)\n"
          "  --seed S             seed of the local search (default 1)\n"
          "  --allow-unreachable  cover only the free cells reachable from the starts\n"
          "  --out PLAN.json      output file (written only on success)\n"
          "\n"
          "Exit codes: 0 ok, 2 bad input (nothing written), 1 internal error.\n";
  return text.str();
}

int parsePositiveInt(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  int value = 0;
  try {
    value = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || value < 1) throw UsageError(option + " needs a positive integer, got '" + text + "'");
  return value;
}

double parseNonNegative(const std::string& option, const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(value) || value < 0.0) {
    throw UsageError(option + " needs " + what + ", got '" + text + "'");
  }
  return value;
}

}  // namespace

int planCommand(const Arguments& args) {
  const std::string kUsage = usage();
  ParsedArguments parsed;
  int robots = 0;
  std::vector<VertexId> starts;
  PlannerOptions options;
  bool algorithm_given = false;
  PlannerAlgorithm algorithm = PlannerAlgorithm::kImproved;
  try {
    parsed = parseArguments(args, {{"--map", true, false},
                                   {"--robots", true, false},
                                   {"--start", true, false},
                                   {"--starts", true, false},
                                   {"--spread-starts", false, false},
                                   {"--algorithm", true, false},
                                   {"--time-limit", true, false},
                                   {"--seed", true, false},
                                   {"--allow-unreachable", false, false},
                                   {"--out", true, false}});
    if (parsed.help) {
      std::cout << kUsage;
      return kExitOk;
    }
    requireOperands(parsed, 0, 0, "operands (everything is an option)");
    if (!parsed.has("--map")) throw UsageError("--map is required");
    if (!parsed.has("--robots")) throw UsageError("--robots is required");
    if (!parsed.has("--out")) throw UsageError("--out is required");
    robots = parsePositiveInt("--robots", parsed.value("--robots"));
    if (parsed.has("--start") + parsed.has("--starts") + parsed.has("--spread-starts") > 1) {
      throw UsageError("give one of --start, --starts and --spread-starts, not both");
    }
    if (parsed.has("--start")) starts.assign(robots, parseVertexId("--start", parsed.value("--start")));
    if (parsed.has("--starts")) {
      starts = parseVertexList("--starts", parsed.value("--starts"));
      if (static_cast<int>(starts.size()) != robots) {
        throw UsageError("--starts lists " + std::to_string(starts.size()) + " vertices for " + std::to_string(robots) +
                         " robots");
      }
    }
    if (parsed.has("--algorithm")) {
      algorithm_given = true;
      if (!parseAlgorithm(parsed.value("--algorithm"), &algorithm)) {
        throw UsageError("unknown --algorithm '" + parsed.value("--algorithm") + "'");
      }
    }
    if (parsed.has("--time-limit"))
      options.time_limit_s =
          parseNonNegative("--time-limit", parsed.value("--time-limit"), "a non-negative number of seconds");
    if (parsed.has("--seed")) {
      options.seed = static_cast<std::uint32_t>(parsePositiveInt("--seed", parsed.value("--seed")));
    }
  } catch (const UsageError& e) {
    return reportUsageError(std::cerr, "plan", e.what(), kUsage);
  }
  const std::string map_path = parsed.value("--map");
  const std::string out_path = parsed.value("--out");

  GridMap map;
  try {
    map = loadMap(map_path);
  } catch (const MapFormatError& e) {
    return reportBadInput(std::cerr, e.what());
  }
  const NavigationGraph full_graph(map);
  if (full_graph.vertexCount() == 0) return reportBadInput(std::cerr, map_path + ": the map has no free cell");
  if (parsed.has("--spread-starts")) starts = farthestPointStarts(full_graph, robots);
  if (starts.empty()) starts.assign(robots, full_graph.vertices().front());
  int unreachable = 0;
  const std::string why = validateStarts(full_graph, starts, &unreachable);
  if (!why.empty()) return reportBadInput(std::cerr, map_path + ": " + why);
  const bool allow_unreachable = parsed.has("--allow-unreachable");
  if (unreachable > 0 && !allow_unreachable) {
    std::ostringstream message;
    message << map_path << ": " << unreachable << " of " << full_graph.vertexCount()
            << " free cells are unreachable from the starts (pass --allow-unreachable to cover only the "
               "reachable part)";
    return reportBadInput(std::cerr, message.str());
  }
  const NavigationGraph graph = unreachable > 0 ? NavigationGraph(blockUnreachable(full_graph, starts)) : full_graph;
  if (!algorithm_given) algorithm = defaultAlgorithm(graph.vertexCount());

  const auto begin = std::chrono::steady_clock::now();
  CoveragePlanResult result;
  try {
    result = planCoverage(graph, starts, algorithm, options);
  } catch (const std::invalid_argument& e) {
    return reportBadInput(std::cerr, map_path + ": " + e.what());
  }
  const double runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (result.plan.status != PlanStatus::kComplete) {
    std::cerr << "error: " << algorithmName(algorithm) << " could not complete the coverage: " << result.plan.unvisited
              << " free cells were not reached (the thesis's nearest-neighbour planner "
              << "can get stuck; try another --algorithm)\n";
    return kExitBadInput;
  }

  std::vector<RobotResult> robot_results;
  for (int i = 0; i < robots; ++i) {
    RobotResult r;
    r.id = i;
    r.start = starts[i];
    r.path = result.plan.walks[i];
    robot_results.push_back(r);
  }
  CoverageReport report = makeCoverageReport(graph, map_path, algorithmName(algorithm), robot_results, 1);
  report.free_cells = full_graph.vertexCount();
  report.lower_bound = result.lower_bound.value;
  report.lower_bound_kind = result.lower_bound.kind;
  report.runtime_s = runtime;
  if (allow_unreachable) report.unreachable_cells = unreachable;
  if (!report.complete) {
    std::cerr << "internal error: the plan does not cover every reachable free cell\n";
    return kExitInternalError;
  }
  auto number = [](double x) {
    JsonWriter w;
    w.value(x);
    return w.str();
  };
  report.extra.emplace_back("gap", report.lower_bound > 0
                                       ? number(static_cast<double>(report.metrics.max_length) / report.lower_bound)
                                       : std::string("null"));
  report.extra.emplace_back("time_limit_s", number(options.time_limit_s));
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
    report.extra.emplace_back("timing", w.str());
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

namespace {

const char* const kRobotsUsage =
    "usage: coverage robots --map MAP --max-robots N [--start V] [--algorithm NAME] [--time-limit S]\n"
    "                       [--weights L1,L2,L3] [--allow-unreachable]\n"
    "\n"
    "Plans with 1..N robots sharing one start and prints, per count, max(l_i), sum(l_i), sigma(l_i), the lower\n"
    "bound and the loss L_R = L1 max_N + L2 sum_N + L3 sigma_N of thesis eq. 5.2 (each index divided by its\n"
    "maximum over the sweep), then R_best = argmin L_R (eq. 5.3) and the weights used.\n"
    "\n"
    "  --map MAP            map file\n"
    "  --max-robots N       largest robot count (>= 1)\n"
    "  --start V            the shared start (default: the first free cell in id order)\n"
    "  --algorithm NAME     planner (default: improved up to 5000 free cells, partition above)\n"
    "  --time-limit S       budget per plan of improved/partition [s] (default 1)\n"
    "  --weights L1,L2,L3   lambda weights (default 1,0.5,0.1; the thesis gives only their order)\n"
    "  --allow-unreachable  cover only the free cells reachable from the start\n"
    "\n"
    "Exit codes: 0 ok, 2 bad input, 1 internal error.\n";

std::vector<double> parseWeights(const std::string& text) {
  std::vector<double> values;
  std::stringstream items(text);
  std::string item;
  while (std::getline(items, item, ',')) values.push_back(parseNonNegative("--weights", item, "non-negative numbers"));
  if (values.size() != 3) throw UsageError("--weights needs three non-negative numbers L1,L2,L3");
  return values;
}

}  // namespace

int robotsCommand(const Arguments& args) {
  ParsedArguments parsed;
  int max_robots = 0;
  PlannerOptions options;
  options.time_limit_s = 1.0;
  RobotCountWeights weights;
  PlannerAlgorithm algorithm = PlannerAlgorithm::kImproved;
  bool algorithm_given = false;
  VertexId start = -1;
  try {
    parsed = parseArguments(args, {{"--map", true, false},
                                   {"--max-robots", true, false},
                                   {"--start", true, false},
                                   {"--algorithm", true, false},
                                   {"--time-limit", true, false},
                                   {"--weights", true, false},
                                   {"--allow-unreachable", false, false}});
    if (parsed.help) {
      std::cout << kRobotsUsage;
      return kExitOk;
    }
    requireOperands(parsed, 0, 0, "operands (everything is an option)");
    if (!parsed.has("--map")) throw UsageError("--map is required");
    if (!parsed.has("--max-robots")) throw UsageError("--max-robots is required");
    max_robots = parsePositiveInt("--max-robots", parsed.value("--max-robots"));
    if (parsed.has("--start")) start = parseVertexId("--start", parsed.value("--start"));
    if (parsed.has("--algorithm")) {
      algorithm_given = true;
      if (!parseAlgorithm(parsed.value("--algorithm"), &algorithm)) {
        throw UsageError("unknown --algorithm '" + parsed.value("--algorithm") + "'");
      }
    }
    if (parsed.has("--time-limit"))
      options.time_limit_s =
          parseNonNegative("--time-limit", parsed.value("--time-limit"), "a non-negative number of seconds");
    if (parsed.has("--weights")) {
      const std::vector<double> w = parseWeights(parsed.value("--weights"));
      weights.max_length = w[0];
      weights.total_length = w[1];
      weights.std_length = w[2];
    }
  } catch (const UsageError& e) {
    return reportUsageError(std::cerr, "robots", e.what(), kRobotsUsage);
  }
  const std::string map_path = parsed.value("--map");
  GridMap map;
  try {
    map = loadMap(map_path);
  } catch (const MapFormatError& e) {
    return reportBadInput(std::cerr, e.what());
  }
  const NavigationGraph full_graph(map);
  if (full_graph.vertexCount() == 0) return reportBadInput(std::cerr, map_path + ": the map has no free cell");
  if (start < 0) start = full_graph.vertices().front();
  int unreachable = 0;
  const std::string why = validateStarts(full_graph, {start}, &unreachable);
  if (!why.empty()) return reportBadInput(std::cerr, map_path + ": " + why);
  if (unreachable > 0 && !parsed.has("--allow-unreachable")) {
    std::ostringstream message;
    message << map_path << ": " << unreachable << " of " << full_graph.vertexCount()
            << " free cells are unreachable from the start (pass --allow-unreachable to cover only the "
               "reachable part)";
    return reportBadInput(std::cerr, message.str());
  }
  const NavigationGraph graph = unreachable > 0 ? NavigationGraph(blockUnreachable(full_graph, {start})) : full_graph;
  if (!algorithm_given) algorithm = defaultAlgorithm(graph.vertexCount());
  RobotCountResult result;
  try {
    result = sweepRobotCount(graph, start, max_robots, algorithm, options, weights);
  } catch (const std::invalid_argument& e) {
    return reportBadInput(std::cerr, map_path + ": " + e.what());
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
