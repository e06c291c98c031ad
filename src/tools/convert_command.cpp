// `coverage convert IN OUT`: loads a map and saves it in the format of OUT's extension.
#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "swarm_coverage/core/map_io.h"

namespace swarm_coverage {
namespace tools {

namespace {

const char* const kUsage =
    "usage: coverage convert IN OUT\n"
    "\n"
    "Loads the map IN and writes it to OUT; both formats are chosen by extension: .txt/.grid thesis grid,\n"
    ".map Moving AI, .yaml/.yml ROS map_server (writes OUT and a .pgm image next to it), .adj adjacency\n"
    "matrix (writes OUT and the sibling .pos file; at most 10000 free cells). Cell size and origin survive\n"
    "only in .yaml. Nothing is written when anything fails.\n"
    "\n"
    "  -h, --help  this text\n"
    "\n"
    "Exit codes: 0 ok, 2 bad input map / unsupported output / bad arguments, 1 internal error.\n";

}  // namespace

std::string convertUsage() { return kUsage; }

int convertCommand(const Arguments& args) {
  std::string in;
  std::string out;
  int exit_code = kExitOk;
  const auto read = [&](const ParsedArguments& parsed) {
    requireOperands(parsed, 2, 2, parsed.positional.empty() ? "IN and OUT" : "OUT");
    in = parsed.positional[0];
    out = parsed.positional[1];
  };
  if (!readCommandLine(args, {}, "convert", kUsage, read, &exit_code)) return exit_code;
  try {
    formatFromPath(out);  // refuse an unsupported output before reading the input
    const GridMap map = loadMap(in);
    saveMap(map, out);
  } catch (const MapFormatError& e) {
    return reportBadInput(std::cerr, e.what());
  }
  std::cout << "wrote " << out << "\n";
  return kExitOk;
}

}  // namespace tools
}  // namespace swarm_coverage
