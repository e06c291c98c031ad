#include "planning_options.h"

#include <cstdint>
#include <limits>
#include <sstream>

namespace swarm_coverage {
namespace tools {

namespace {

std::string numberText(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

}  // namespace

std::vector<CommandOption> planningOptions(StartOptions starts, double default_time_limit_s,
                                           const std::vector<CommandOption>& own) {
  std::vector<CommandOption> options = {{"--map", "MAP", "map file (any format check-map reads)"}};
  options.insert(options.end(), own.begin(), own.end());
  if (starts == StartOptions::kPerRobot) {
    options.push_back({"--start", "V", "every robot starts at vertex V (id row*width+col)"});
    options.push_back({"--starts", "V1,..", "one start per robot (N values; one value: every robot there)"});
    options.push_back({"--spread-starts", "",
                       "robots start at N well-spread vertices (farthest-point sampling from the\n"
                       "first cell of the largest component)\n"
                       "default: every robot at the first free cell in id order"});
  } else {
    options.push_back({"--start", "V",
                       "the start every robot shares (id row*width+col)\n"
                       "default: the first free cell in id order"});
  }
  std::string names;
  for (const std::string& name : algorithmNames()) names += " " + name;
  options.push_back({"--algorithm", "NAME",
                     "one of:" + names + "\ndefault: improved up to " + std::to_string(kMaxAllPairsVertices) +
                         " free cells, partition above"});
  options.push_back({"--time-limit", "S",
                     "search budget of one plan of improved/partition [s] (default " +
                         numberText(default_time_limit_s) + ", at most " + numberText(kMaxTimeLimit) +
                         ");\nbuilding the distances and the greedy start come on top"});
  options.push_back({"--seed", "S", "seed of the local search (default 1)"});
  options.push_back({"--allow-unreachable", "",
                     std::string("cover only the free cells reachable from the start") +
                         (starts == StartOptions::kPerRobot ? "s" : "")});
  return options;
}

PlanningOptions parsePlanningOptions(const ParsedArguments& parsed, int robots, double default_time_limit_s) {
  PlanningOptions o;
  if (!parsed.has("--map")) throw UsageError("--map is required");
  o.map_path = parsed.value("--map");
  if (parsed.has("--start") + parsed.has("--starts") + parsed.has("--spread-starts") > 1) {
    throw UsageError("give one of --start, --starts and --spread-starts, not both");
  }
  o.starts = parseStartOptions(parsed, robots);
  o.spread_starts = parsed.has("--spread-starts");
  if (parsed.has("--algorithm")) {
    o.algorithm_given = true;
    if (!parseAlgorithm(parsed.value("--algorithm"), &o.algorithm)) {
      std::string names;
      for (const std::string& name : algorithmNames()) names += (names.empty() ? "" : ", ") + name;
      throw UsageError("unknown --algorithm '" + parsed.value("--algorithm") + "' (one of " + names + ")");
    }
  }
  o.planner.time_limit_s = default_time_limit_s;
  if (parsed.has("--time-limit")) {
    o.planner.time_limit_s = parseNumber("--time-limit", parsed.value("--time-limit"), 0.0, kMaxTimeLimit);
  }
  if (parsed.has("--seed")) {
    o.planner.seed = static_cast<std::uint32_t>(
        parseInteger("--seed", parsed.value("--seed"), 0, std::numeric_limits<std::uint32_t>::max()));
  }
  o.allow_unreachable = parsed.has("--allow-unreachable");
  return o;
}

}  // namespace tools
}  // namespace swarm_coverage
