// `coverage online`: runs an online coverage algorithm (thesis ch. 3) in the discrete swarm simulator and
// writes the result JSON of interfaces.md.
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <vector>

#include "cli_args.h"
#include "commands.h"
#include "coverage_problem.h"
#include "swarm_coverage/core/atomic_file.h"
#include "swarm_coverage/core/coverage_report.h"
#include "swarm_coverage/core/json_writer.h"
#include "swarm_coverage/online/offline_phase_cache.h"
#include "swarm_coverage/online/online_algorithm_factory.h"
#include "swarm_coverage/online/online_lower_bound.h"
#include "swarm_coverage/online/patrol_graph_star.h"
#include "swarm_coverage/online/swarm_simulator.h"
#include "swarm_coverage/online/transition_matrix.h"

namespace swarm_coverage {
namespace tools {

namespace {

/// The options of `coverage online`, in the order of its usage line and --help.
std::vector<CommandOption> onlineOptions() {
  return {
      {"--map", "MAP", "", true},
      {"--robots", "N", "number of robots (1.." + std::to_string(kMaxRobots) + ")", true},
      {"--algorithm", "nc|lrta|ec|pg", "", true},
      {"--out", "RUN.json", "", true},
      {"--min-visits", "C", "visits every free cell needs (default 1)"},
      {"--start", "V", "every robot starts at vertex V (id row*width+col); default: the first free cell", false, false,
       "start"},
      {"--starts", "V1,V2,..", "one start per robot (one value: every robot there)", false, false, "start"},
      {"--seed", "S", "seed of tie-breaking and channel faults (default 1)"},
      {"--allow-unreachable", "", "cover only the cells reachable from the starts instead of failing"},
      {"--max-steps", "S", "budget: synchronous steps, or time units with --async (default 10000000)"},
      {"--async", "", "asynchronous simulation (continuous time, delayed deliveries)"},
      {"--loss", "P", "probability that a message to another robot is lost (default 0)"},
      {"--duplicates", "P", "probability that a delivered message arrives twice (default 0)"},
      {"--delay", "D", "--async: mean message delay [moves] (default 0)"},
      {"--jitter", "J", "--async: a move takes 1 +- J time units, 0 <= J < 1 (default 0)"},
      {"--fail", "ROBOT:AT", "robot ROBOT stops at step (time) AT; may be repeated", false, true},
      {"--transition-matrix", "FILE", "pg: use this P (written by the offline phase) instead of computing it", false,
       false, "p"},
      {"--uniform-p", "", "pg: skip the offline phase, use the uniform P of eq. 3.3", false, false, "p"},
      {"--epsilon", "E", "pg: floor on every edge probability in the offline phase (default 0.1)"},
      {"--save-transition-matrix", "FILE", "pg: also write the P used (text, see --transition-matrix)"},
      {"--offline-cache", "DIR",
       "pg: cache folder of the offline phase (default $SWARM_COVERAGE_CACHE_DIR, else\n"
       "$XDG_CACHE_HOME/swarm_coverage/offline-phase, else ~/.cache/swarm_coverage/...)",
       false, false, "cache"},
      {"--no-offline-cache", "", "pg: compute the offline phase even if cached, and do not cache it", false, false,
       "cache"},
  };
}

const char* const kDescription =
    "Simulates N robots running Node Counting (nc), LRTA* (lrta), Edge Counting (ec) or PatrolGRAPH* (pg) on\n"
    "the 4-connected graph of MAP until every free cell has been visited C times (thesis eq. 5.1), and writes\n"
    "the result JSON (paths, metrics, a lower bound for open walks) to RUN.json.\n";

const char* const kNotes =
    "pg runs the offline phase (thesis 3.4.1: a convex program solved to a certified optimum; about 20 s of CPU\n"
    "on Berlin_1_256) unless --transition-matrix or --uniform-p is given; its result is cached per map and\n"
    "options, and the report's \"transition_matrix\" says method, residual, bound, time and cache use.\n"
    "An incomplete run (budget used up, every robot failed, or no robot\n"
    "could move) is still written, with \"complete\": false, and a warning on stderr that says which.\n"
    "Exit codes: 0 ok, 2 bad map / bad start / unreachable cells / bad arguments (nothing written), 1 internal\n"
    "error.\n";

struct Options {
  std::string map;
  std::string out;
  std::string algorithm;
  int robots = 0;
  int min_visits = 1;
  std::vector<VertexId> starts;  // empty: default start
  bool allow_unreachable = false;
  SimulationOptions sim;
  std::string transition_matrix;
  std::string save_transition_matrix;
  bool uniform_p = false;
  TransitionOptimizerOptions offline;
  std::string offline_cache;  // "" = no cache
};

/// One `--fail ROBOT:AT` value; errors name the whole value and what each part must be.
RobotFailure parseFailure(const std::string& text, int robots) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) throw UsageError("--fail '" + text + "' must be ROBOT:AT");
  const std::string robot = text.substr(0, colon);
  const std::string at = text.substr(colon + 1);
  RobotFailure failure;
  try {
    failure.robot = static_cast<int>(parseInteger("ROBOT", robot, 0, robots - 1));
    failure.at = parseNumber("AT", at, 0.0, std::numeric_limits<double>::infinity());
  } catch (const UsageError& e) {
    throw UsageError("--fail '" + text + "': " + e.what() +
                     " (ROBOT: a robot id 0..N-1; AT: the step, or time with --async, it stops at)");
  }
  return failure;
}

/// Whether every robot has failed by the end of the run (all of them in --fail with AT <= the run's end).
bool allRobotsFailed(const std::vector<RobotFailure>& failures, int robots, double end) {
  std::vector<bool> failed(static_cast<std::size_t>(robots), false);
  for (const RobotFailure& f : failures) {
    if (f.at <= end) failed[static_cast<std::size_t>(f.robot)] = true;
  }
  for (bool f : failed) {
    if (!f) return false;
  }
  return true;
}

Options parse(const ParsedArguments& parsed) {
  Options o;
  requireOptions(parsed, onlineOptions());
  requireOperands(parsed, 0, 0, "");
  o.map = parsed.value("--map");
  o.out = parsed.value("--out");
  o.algorithm = parsed.value("--algorithm");
  bool known = false;
  for (const std::string& name : onlineAlgorithmNames()) known = known || name == o.algorithm;
  if (!known) throw UsageError("--algorithm '" + o.algorithm + "' is not one of nc, lrta, ec, pg");
  o.robots = parseRobotCount(parsed, "--robots");
  if (parsed.has("--min-visits"))
    o.min_visits = static_cast<int>(parseInteger("--min-visits", parsed.value("--min-visits"), 1, 1000000));
  o.sim.min_visits = o.min_visits;
  o.starts = parseStartOptions(parsed, o.robots);
  if (parsed.has("--seed"))
    o.sim.seed = static_cast<std::uint64_t>(parseInteger("--seed", parsed.value("--seed"), 0, 9223372036854775807LL));
  o.allow_unreachable = parsed.has("--allow-unreachable");
  if (parsed.has("--max-steps"))
    o.sim.max_steps = parseInteger("--max-steps", parsed.value("--max-steps"), 0, 1000000000000LL);
  if (parsed.has("--async")) o.sim.mode = SimulationOptions::Mode::kAsynchronous;
  if (parsed.has("--loss")) o.sim.loss_probability = parseNumber("--loss", parsed.value("--loss"), 0.0, 1.0, false);
  if (parsed.has("--duplicates"))
    o.sim.duplicate_probability = parseNumber("--duplicates", parsed.value("--duplicates"), 0.0, 1.0, false);
  const bool async = o.sim.mode == SimulationOptions::Mode::kAsynchronous;
  if ((parsed.has("--delay") || parsed.has("--jitter")) && !async)
    throw UsageError("--delay and --jitter need --async");
  if (parsed.has("--delay")) o.sim.message_delay = parseNumber("--delay", parsed.value("--delay"), 0.0, 1e9, false);
  if (parsed.has("--jitter"))
    o.sim.move_time_jitter = parseNumber("--jitter", parsed.value("--jitter"), 0.0, 1.0, true);
  for (const std::string& f : parsed.values("--fail")) {
    o.sim.failures.push_back(parseFailure(f, o.robots));
  }
  if (parsed.has("--transition-matrix") && parsed.has("--uniform-p"))
    throw UsageError("give --transition-matrix or --uniform-p, not both");
  if ((parsed.has("--transition-matrix") || parsed.has("--uniform-p")) && o.algorithm != "pg")
    throw UsageError("--transition-matrix and --uniform-p apply to --algorithm pg only");
  o.transition_matrix = parsed.value("--transition-matrix");
  o.uniform_p = parsed.has("--uniform-p");
  if (parsed.has("--save-transition-matrix") && o.algorithm != "pg")
    throw UsageError("--save-transition-matrix applies to --algorithm pg only");
  o.save_transition_matrix = parsed.value("--save-transition-matrix");
  if (parsed.has("--offline-cache") && parsed.has("--no-offline-cache"))
    throw UsageError("give --offline-cache or --no-offline-cache, not both");
  if ((parsed.has("--offline-cache") || parsed.has("--no-offline-cache")) &&
      (o.algorithm != "pg" || o.uniform_p || parsed.has("--transition-matrix")))
    throw UsageError("--offline-cache and --no-offline-cache apply to the offline phase of --algorithm pg only");
  o.offline_cache = parsed.has("--offline-cache") ? parsed.value("--offline-cache") : defaultOfflinePhaseCacheDir();
  if (parsed.has("--offline-cache") && o.offline_cache.empty()) throw UsageError("--offline-cache needs a folder");
  if (parsed.has("--no-offline-cache")) o.offline_cache.clear();
  if (parsed.has("--epsilon")) {
    if (o.algorithm != "pg" || o.uniform_p || parsed.has("--transition-matrix"))
      throw UsageError("--epsilon applies to the offline phase of --algorithm pg only");
    o.offline.epsilon = parseNumber("--epsilon", parsed.value("--epsilon"), 0.0, 0.25, false);
    if (o.offline.epsilon == 0.0) throw UsageError("--epsilon must be positive");
  }
  return o;
}

/// Bad input found after the command line was read (a --transition-matrix file that cannot be used):
/// reported as "error: MESSAGE", exit 2.
class BadInput : public std::runtime_error {
 public:
  explicit BadInput(const std::string& what) : std::runtime_error(what) {}
};

/// PatrolGRAPH* with the P the options ask for: read from --transition-matrix, uniform (--uniform-p, maps over
/// kOfflinePhaseVertexLimit free cells, disconnected graphs), or from the offline phase (thesis 3.4.1).
/// Describes the P used in `transition_json` (the report's "transition_matrix" section).
/// @throw BadInput when the --transition-matrix file cannot be opened or does not fit the graph.
std::unique_ptr<OnlineCoverageAlgorithm> makePatrolGraph(const Options& o, const NavigationGraph& graph,
                                                         std::string* transition_json) {
  std::unique_ptr<OnlineCoverageAlgorithm> algorithm;
  JsonWriter w;
  w.beginObject();
  if (!o.transition_matrix.empty()) {
    {
      std::ifstream probe(o.transition_matrix);
      if (!probe) {
        const int reason = errno;
        throw BadInput("cannot open --transition-matrix file " + o.transition_matrix + ": " + std::strerror(reason));
      }
    }
    try {
      algorithm.reset(new PatrolGraphStar(graph, loadTransitionMatrix(graph, o.transition_matrix)));
    } catch (const std::invalid_argument& e) {
      throw BadInput(e.what());
    } catch (const std::runtime_error& e) {
      throw BadInput(e.what());
    }
    w.key("kind");
    w.value("file");
    w.key("file");
    w.value(o.transition_matrix);
  } else if (o.uniform_p || graph.components().count() != 1) {
    algorithm.reset(new PatrolGraphStar(graph));
    w.key("kind");
    w.value("uniform");
    if (!o.uniform_p) {
      w.key("reason");
      w.value("graph not connected: no irreducible P");
    }
  } else {
    const CachedOfflinePhase cached = optimizeTransitionMatrixCached(graph, {}, o.offline, o.offline_cache);
    if (!cached.warning.empty()) std::cerr << "warning: " << cached.warning << "\n";
    const TransitionOptimizationResult& r = cached.result;
    algorithm.reset(new PatrolGraphStar(graph, r.p));
    w.key("kind");
    w.value("optimised");
    w.key("method");
    w.value(r.method);
    w.key("epsilon");
    w.value(o.offline.epsilon);
    w.key("residual");
    w.value(r.residual);
    w.key("uniform_residual");
    w.value(r.uniform_residual);
    w.key("lower_bound");
    w.value(r.lower_bound);
    w.key("relative_gap");
    w.value(r.relativeGap());
    w.key("certified");
    w.value(r.certified);
    w.key("converged");
    w.value(r.converged);
    w.key("iterations");
    w.value(r.iterations);
    w.key("seconds");
    w.value(r.seconds);
    w.key("cache");
    w.value(o.offline_cache.empty() ? "off" : cached.from_cache ? "hit" : "miss");
    if (!cached.file.empty()) {
      w.key("cache_file");
      w.value(cached.file);
    }
  }
  w.endObject();
  *transition_json = w.str();
  return algorithm;
}

/// The report's "simulation" section: mode, seed, the run's steps and time, and what the channel did.
std::string simulationSection(const SimulationOptions& sim, const SimulationResult& result) {
  JsonWriter w;
  w.beginObject();
  w.key("mode");
  w.value(sim.mode == SimulationOptions::Mode::kAsynchronous ? "asynchronous" : "synchronous");
  w.key("seed");
  w.value(static_cast<long long>(sim.seed));
  w.key("steps");
  w.value(result.steps);
  w.key("time");
  w.value(result.time);
  w.key("max_steps");
  w.value(sim.max_steps);
  w.key("messages_sent");
  w.value(result.messages_sent);
  w.key("deliveries");
  w.value(result.deliveries);
  w.key("lost");
  w.value(result.lost);
  w.key("duplicates_ignored");
  w.value(result.duplicates_ignored);
  w.endObject();
  return w.str();
}

/// The report's "failures" section: the --fail values, in order.
std::string failuresSection(const std::vector<RobotFailure>& failures) {
  JsonWriter w;
  w.beginArray();
  for (const RobotFailure& f : failures) {
    w.beginObject();
    w.key("robot");
    w.value(f.robot);
    w.key("at");
    w.value(f.at);
    w.endObject();
  }
  w.endArray();
  return w.str();
}

/// The result JSON of interfaces.md for this run, with the online command's extra sections.
CoverageReport makeOnlineReport(const Options& o, const CoverageProblem& problem, const SimulationResult& result,
                                double runtime_s, const std::string& transition_json) {
  std::vector<RobotResult> robots;
  for (int r = 0; r < o.robots; ++r) robots.push_back(RobotResult{r, o.starts[r], result.paths[r]});
  CoverageReport report = makeCoverageReport(problem.graph, o.map, o.algorithm, std::move(robots), o.min_visits);
  report.lower_bound = onlineLowerBound(problem.graph, o.starts, o.min_visits);
  report.lower_bound_kind = kOnlineLowerBoundKind;
  report.runtime_s = runtime_s;
  if (o.allow_unreachable) addUnreachableCells(&report, problem.unreachable_cells);
  // the online command's own sections, after the common ones (coverage_report.h: extra, in the order added)
  addExtraJson(&report, "simulation", simulationSection(o.sim, result));
  if (!transition_json.empty()) addExtraJson(&report, "transition_matrix", transition_json);
  if (!o.sim.failures.empty()) addExtraJson(&report, "failures", failuresSection(o.sim.failures));
  return report;
}

/// Says on stderr why an incomplete run ended: every robot failed, the budget, or a standstill.
void warnIncomplete(const Options& o, const SimulationResult& result) {
  const bool async = o.sim.mode == SimulationOptions::Mode::kAsynchronous;
  std::cerr << "warning: coverage incomplete after " << result.steps << " steps";
  if (async) std::cerr << " (time " << result.time << ")";
  if (allRobotsFailed(o.sim.failures, o.robots, async ? result.time : static_cast<double>(result.steps))) {
    std::cerr << ": all " << o.robots << " robots failed (--fail)";
  } else if (async) {  // the event loop does not say whether the budget or a standstill ended it
    std::cerr << ": budget --max-steps " << o.sim.max_steps << " used up, or no working robot could move";
  } else if (result.steps >= o.sim.max_steps) {
    std::cerr << ": budget --max-steps " << o.sim.max_steps << " used up";
  } else {
    std::cerr << ": no working robot could move";
  }
  std::cerr << "; result written with \"complete\": false\n";
}

}  // namespace

std::string onlineUsage() {
  const std::vector<CommandOption> options = onlineOptions();
  return usageSynopsis("online", options) + "\n" + kDescription + "\n" + optionHelp(options) + "\n" + kNotes;
}

int onlineCommand(const Arguments& args) {
  Options o;
  int exit_code = kExitOk;
  if (!readCommandLine(
          args, optionSpecs(onlineOptions()), "online", onlineUsage(),
          [&o](const ParsedArguments& parsed) { o = parse(parsed); }, &exit_code)) {
    return exit_code;
  }
  CoverageProblem problem;
  std::string error;
  if (!loadCoverageProblemForCli(o.map, o.robots, o.starts, false, o.allow_unreachable, &problem, &error)) {
    return reportBadInput(std::cerr, error);
  }
  o.starts = problem.starts;

  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<OnlineCoverageAlgorithm> algorithm;
  std::string transition_json;
  try {
    algorithm = o.algorithm == "pg" ? makePatrolGraph(o, problem.graph, &transition_json)
                                    : makeOnlineAlgorithm(o.algorithm, problem.graph);
  } catch (const BadInput& e) {
    return reportBadInput(std::cerr, e.what());
  }
  const SimulationResult result = simulateSwarm(*algorithm, o.starts, o.sim);
  const double runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const CoverageReport report = makeOnlineReport(o, problem, result, runtime, transition_json);

  try {
    std::vector<std::pair<std::string, std::string>> files = {{o.out, toJson(report)}};
    if (!o.save_transition_matrix.empty()) {
      const auto& pg = static_cast<const PatrolGraphStar&>(*algorithm);
      files.emplace_back(o.save_transition_matrix, formatTransitionMatrix(pg.transitionMatrix(), problem.graph));
    }
    writeFilesAtomically(files);
  } catch (const std::runtime_error& e) {
    return reportBadInput(std::cerr, e.what());
  }
  if (!report.complete) warnIncomplete(o, result);
  return kExitOk;
}

}  // namespace tools
}  // namespace swarm_coverage
