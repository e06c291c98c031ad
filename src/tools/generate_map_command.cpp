// `coverage generate-map --omega W --size N [--width W --height H] [--seed S] [--obstacle-fraction F] OUT`:
// writes a random map of thesis chapter 5 (obstacle index omega) with saveMap.
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cli_args.h"
#include "commands.h"
#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/core/random_map.h"

namespace swarm_coverage {
namespace tools {

namespace {

const char* const kUsage =
    "usage: coverage generate-map --omega W --size N [--width W --height H] [--seed S] [--obstacle-fraction F] OUT\n"
    "\n"
    "Writes a random map with obstacle index omega (thesis ch. 5) to OUT, in the format chosen by OUT's\n"
    "extension (.txt thesis grid, .map, .yaml, .adj). Every map has one connected free region.\n"
    "\n"
    "  --omega W              0 obstacle-free; 1 no internal holes, min degree 2; 2 internal holes, min degree 2;\n"
    "                         3 internal holes, min degree 1 (a dead end)\n"
    "  --size N               an N x N map (N >= 4)\n"
    "  --width W, --height H  override the width or height set by --size (each >= 4)\n"
    "  --seed S               random seed, an unsigned 64-bit integer (default 1); the same arguments always\n"
    "                         give the same map\n"
    "  --obstacle-fraction F  target fraction of blocked cells, 0 <= F < 1 (default 0.25; the invariants may\n"
    "                         stop earlier; omega 1..3 maps have at least one obstacle)\n"
    "  -h, --help             this text\n"
    "\n"
    "Exit codes: 0 ok, 2 bad arguments or unwritable OUT (nothing written), 1 internal error.\n";

std::uint64_t parseSeed(const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || text[0] == '+' || *end != '\0' || errno == ERANGE) {
    throw UsageError("--seed needs an unsigned 64-bit integer, not '" + text + "'");
  }
  return value;
}

struct Options {
  int omega = -1;
  int width = -1;
  int height = -1;
  std::uint64_t seed = 1;
  double obstacle_fraction = kDefaultObstacleFraction;
  std::string out;
};

Options parse(const ParsedArguments& parsed) {
  Options o;
  if (!parsed.has("--omega")) throw UsageError("--omega is required");
  o.omega = static_cast<int>(parseInteger("--omega", parsed.value("--omega"), 0, 3));
  const auto side = [&parsed](const char* option, int fallback) {
    return parsed.has(option)
               ? static_cast<int>(parseInteger(option, parsed.value(option), 4, std::numeric_limits<int>::max()))
               : fallback;
  };
  const int size = side("--size", -1);
  o.width = side("--width", size);
  o.height = side("--height", size);
  if (!parsed.has("--size") && !(parsed.has("--width") && parsed.has("--height"))) {
    throw UsageError("--size N (or both --width and --height) is required");
  }
  if (static_cast<long long>(o.width) * o.height > (1LL << 26)) {
    throw UsageError("the map is too large (at most 2^26 cells)");
  }
  if (parsed.has("--seed")) o.seed = parseSeed(parsed.value("--seed"));
  if (parsed.has("--obstacle-fraction"))
    o.obstacle_fraction = parseNumber("--obstacle-fraction", parsed.value("--obstacle-fraction"), 0.0, 1.0, true);
  requireOperands(parsed, 1, 1, "OUT, the map file to write");
  o.out = parsed.positional[0];
  return o;
}

}  // namespace

std::string generateMapUsage() { return kUsage; }

int generateMapCommand(const Arguments& args) {
  Options options;
  int exit_code = kExitOk;
  const std::vector<OptionSpec> specs = {{"--omega", true, false}, {"--size", true, false},
                                         {"--width", true, false}, {"--height", true, false},
                                         {"--seed", true, false},  {"--obstacle-fraction", true, false}};
  if (!readCommandLine(
          args, specs, "generate-map", kUsage, [&options](const ParsedArguments& parsed) { options = parse(parsed); },
          &exit_code)) {
    return exit_code;
  }
  try {
    formatFromPath(options.out);  // fail on a bad extension before generating
    const GridMap map =
        generateRandomMap(options.omega, options.width, options.height, options.seed, options.obstacle_fraction);
    saveMap(map, options.out);
    const NavigationGraph graph(map);
    const int blocked = map.cellCount() - map.freeCount();
    std::ostringstream summary;
    summary << options.out << ": " << map.height() << " rows x " << map.width() << " columns, omega " << options.omega
            << ", seed " << options.seed << ", " << blocked << " blocked cells (" << std::fixed << std::setprecision(1)
            << 100.0 * blocked / map.cellCount() << "%), min degree " << graph.minDegree() << ", internal holes "
            << countInternalHoles(map) << "\n";
    std::cout << summary.str();
  } catch (const MapFormatError& e) {
    return reportBadInput(std::cerr, e.what());
  }
  return kExitOk;
}

}  // namespace tools
}  // namespace swarm_coverage
