#include "planning_options.h"

#include <cstdint>
#include <limits>
#include <sstream>

namespace swarm_coverage {
namespace tools {

std::vector<OptionSpec> planningOptionSpecs(StartOptions starts, std::vector<OptionSpec> own) {
  own.push_back({"--map", true, false});
  own.push_back({"--start", true, false});
  if (starts == StartOptions::kPerRobot) {
    own.push_back({"--starts", true, false});
    own.push_back({"--spread-starts", false, false});
  }
  own.push_back({"--algorithm", true, false});
  own.push_back({"--time-limit", true, false});
  own.push_back({"--seed", true, false});
  own.push_back({"--allow-unreachable", false, false});
  return own;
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

std::string planningOptionsHelp(StartOptions starts, double default_time_limit_s, const std::string& own_options) {
  std::ostringstream text;
  text << "  --map MAP            map file (any format check-map reads)\n" << own_options;
  if (starts == StartOptions::kPerRobot) {
    text << "  --start V            every robot starts at vertex V (id row*width+col)\n"
            "  --starts V1,..       one start per robot (N values; one value: every robot there)\n"
            "  --spread-starts      robots start at N well-spread vertices (farthest-point sampling from the\n"
            "                       first cell of the largest component)\n"
            "                       default: every robot at the first free cell in id order\n";
  } else {
    text << "  --start V            the start every robot shares (id row*width+col)\n"
            "                       default: the first free cell in id order\n";
  }
  text << "  --algorithm NAME     one of:";
  for (const std::string& name : algorithmNames()) text << " " << name;
  text << "\n"
          "                       default: improved up to "
       << kMaxAllPairsVertices
       << " free cells, partition above\n"
          "  --time-limit S       search budget of one plan of improved/partition [s] (default "
       << default_time_limit_s << ", at most " << kMaxTimeLimit
       << ");\n"
          "                       building the distances and the greedy start come on top\n"
          "  --seed S             seed of the local search (default 1)\n"
          "  --allow-unreachable  cover only the free cells reachable from the start"
       << (starts == StartOptions::kPerRobot ? "s" : "")
       << "\n"
          "  -h, --help           this text\n";
  return text.str();
}

}  // namespace tools
}  // namespace swarm_coverage
