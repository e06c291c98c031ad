// `coverage check-map MAP [--start V]... [--allow-unreachable]`: validates a map and prints a summary.
#include <algorithm>
#include <iostream>
#include <sstream>

#include "cli_args.h"
#include "commands.h"
#include "coverage_problem.h"
#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {
namespace tools {

namespace {

const char* const kUsage =
    "usage: coverage check-map MAP [--start V]... [--allow-unreachable]\n"
    "\n"
    "Loads MAP (.txt/.grid thesis grid, .map Moving AI, .yaml/.yml ROS map_server, .adj + .pos adjacency\n"
    "graph) and prints its size, cell size, free/blocked cells, edges, connected components and min/max\n"
    "degree of the 4-connected navigation graph.\n"
    "\n"
    "  --start V            a start vertex (id row*width+col); may be repeated. Checks that every start is a\n"
    "                       free cell and that every free cell is reachable from the starts.\n"
    "  --allow-unreachable  report unreachable free cells instead of failing on them\n"
    "  -h, --help           this text\n"
    "\n"
    "Exit codes: 0 ok, 2 bad map / bad start / unreachable cells / bad arguments, 1 internal error.\n";

}  // namespace

std::string checkMapUsage() { return kUsage; }

int checkMapCommand(const Arguments& args) {
  std::string path;
  std::vector<VertexId> starts;
  bool allow_unreachable = false;
  int exit_code = kExitOk;
  const auto read = [&](const ParsedArguments& parsed) {
    requireOperands(parsed, 1, 1, "MAP");
    path = parsed.positional[0];
    for (const std::string& v : parsed.values("--start")) starts.push_back(parseVertexId("--start", v));
    allow_unreachable = parsed.has("--allow-unreachable");
  };
  if (!readCommandLine(args, {{"--start", true, true}, {"--allow-unreachable", false, false}}, "check-map", kUsage,
                       read, &exit_code)) {
    return exit_code;
  }

  GridMap map;
  MapFormat format;
  try {
    format = formatFromPath(path);
    map = loadMap(path);
  } catch (const MapFormatError& e) {
    return reportBadInput(std::cerr, e.what());
  }
  const NavigationGraph graph(map);
  const Components components = graph.components();
  const int largest = components.size.empty() ? 0 : *std::max_element(components.size.begin(), components.size.end());

  std::ostringstream out;
  out << "file: " << path << "\n"
      << "format: " << formatName(format) << "\n"
      << "size: " << map.height() << "x" << map.width() << " (HxW)\n"
      << "cell size [m]: " << map.cellSize() << "\n"
      << "origin [m]: " << map.originX() << " " << map.originY() << "\n"
      << "free cells: " << graph.vertexCount() << "\n"
      << "blocked cells: " << map.cellCount() - graph.vertexCount() << "\n"
      << "edges: " << graph.edgeCount() << "\n"
      << "connected components: " << components.count() << " (largest " << largest << ")\n"
      << "degree: min " << graph.minDegree() << ", max " << graph.maxDegree() << " (delta, Delta)\n";

  if (!starts.empty()) {
    for (VertexId s : starts) {
      int unreachable = 0;
      const std::string why = validateStarts(graph, {s}, &unreachable);
      if (!why.empty()) {
        std::ostringstream message;
        message << path << ": --start " << s << ": " << why;
        return reportBadInput(std::cerr, message.str());
      }
    }
    int unreachable = 0;
    validateStarts(graph, starts, &unreachable);
    if (unreachable > 0 && !allow_unreachable) {
      return reportBadInput(std::cerr, unreachableMessage(path, unreachable, graph.vertexCount(), false));
    }
    out << "starts:";
    for (VertexId s : starts) out << " " << s;
    out << "\nunreachable free cells: " << unreachable << " of " << graph.vertexCount() << "\n";
  }
  std::cout << out.str();
  return kExitOk;
}

}  // namespace tools
}  // namespace swarm_coverage
