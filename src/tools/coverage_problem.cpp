#include "coverage_problem.h"

#include <sstream>
#include <utility>

#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/offline/partition_planner.h"

namespace swarm_coverage {
namespace tools {

bool loadCoverageProblem(const std::string& map_path, int robots, const std::vector<VertexId>& starts,
                         bool spread_starts, bool allow_unreachable, CoverageProblem* problem, std::string* error) {
  GridMap map;
  try {
    map = loadMap(map_path);
  } catch (const MapFormatError& e) {
    *error = e.what();
    return false;
  }
  NavigationGraph graph(std::move(map));
  if (graph.vertexCount() == 0) {
    *error = map_path + ": the map has no free cell";
    return false;
  }
  problem->starts = starts;
  if (problem->starts.empty() && spread_starts) problem->starts = farthestPointStarts(graph, robots);
  if (problem->starts.empty()) problem->starts.assign(robots, graph.vertices().front());
  problem->free_cells = graph.vertexCount();
  problem->unreachable = 0;
  const std::string why = validateStarts(graph, problem->starts, &problem->unreachable);
  if (!why.empty()) {
    *error = map_path + ": " + why;
    return false;
  }
  if (problem->unreachable > 0) {
    if (!allow_unreachable) {
      *error = unreachableMessage(map_path, problem->unreachable, graph.vertexCount(), robots == 1);
      return false;
    }
    graph = NavigationGraph(blockUnreachable(graph, problem->starts));
  }
  problem->graph = std::move(graph);
  return true;
}

std::string unreachableMessage(const std::string& map_path, int unreachable, int free_cells, bool one_start) {
  std::ostringstream message;
  message << map_path << ": " << unreachable << " of " << free_cells << " free cells are unreachable from the "
          << (one_start ? "start" : "starts") << " (pass --allow-unreachable to cover only the reachable part)";
  return message.str();
}

}  // namespace tools
}  // namespace swarm_coverage
