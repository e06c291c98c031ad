/// @file planning_options.h
/// The options that `coverage plan` and `coverage robots` share (the offline planners of thesis ch. 4):
/// --map, the start options, --algorithm, --time-limit, --seed and --allow-unreachable. Each is declared with
/// its --help text in planningOptions() and parsed in parsePlanningOptions(), once.
#pragma once

#include <string>
#include <vector>

#include "cli_args.h"
#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/offline/coverage_planner.h"

namespace swarm_coverage {
namespace tools {

/// The largest --time-limit [s] (about 11.6 days): a longer budget is no budget a user means, and larger
/// values used to overflow the search's deadline (review item 12).
constexpr double kMaxTimeLimit = 1e6;

/// Which start options a planning command takes.
enum class StartOptions {
  kShared,   ///< only `--start V`: one start that every robot shares (`robots`, the thesis's §5.2 setting)
  kPerRobot  ///< `--start V`, `--starts V1,..` (one per robot) or `--spread-starts` (`plan`)
};

/// The shared planning options of one command line.
struct PlanningOptions {
  std::string map_path;          ///< --map (required)
  std::vector<VertexId> starts;  ///< --start (once per robot; one element with kShared) or --starts; empty: default
  bool spread_starts = false;    ///< --spread-starts: farthest-point starts (kPerRobot only)
  bool algorithm_given = false;  ///< false: the caller picks defaultAlgorithm(|V|) once the graph is known
  PlannerAlgorithm algorithm = PlannerAlgorithm::kImproved;  ///< --algorithm
  PlannerOptions planner;                                    ///< --time-limit [s] and --seed
  bool allow_unreachable = false;                            ///< --allow-unreachable
};

/// The option table of a planning command, in --help order: --map, the command's `own` options, then the
/// shared ones (the start options of `starts`, --algorithm, --time-limit with its default
/// `default_time_limit_s` [s], --seed, --allow-unreachable). cli_args.h's optionSpecs() gives the parser's
/// specs and optionHelp() the --help lines.
std::vector<CommandOption> planningOptions(StartOptions starts, double default_time_limit_s,
                                           const std::vector<CommandOption>& own);

/// Reads the shared options from `parsed` (parsed against planningOptionSpecs, so --starts and
/// --spread-starts are only there for kPerRobot). `robots` is the robot count that `--start` is repeated
/// for and that `--starts` must list (1 for kShared); `default_time_limit_s` [s] applies without --time-limit.
/// @throw UsageError naming the option for a missing --map, a bad or unknown value, or conflicting start options.
PlanningOptions parsePlanningOptions(const ParsedArguments& parsed, int robots, double default_time_limit_s);

}  // namespace tools
}  // namespace swarm_coverage
