#include "coverage_problem.h"

#include <sstream>

#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/offline/partition_planner.h"

namespace swarm_coverage {
namespace tools {

bool loadCoverageProblemForCli(const std::string& map_path, int robots, const std::vector<VertexId>& starts,
                               bool spread_starts, bool allow_unreachable, CoverageProblem* problem,
                               std::string* error) {
  StartChooser spread;
  if (spread_starts) spread = [](const NavigationGraph& graph, int count) { return farthestPointStarts(graph, count); };
  try {
    *problem = loadCoverageProblem(map_path, starts, robots, allow_unreachable, spread);
  } catch (const MapFormatError& e) {
    *error = e.what();
    return false;
  } catch (const CoverageProblemError& e) {
    *error = e.reason() == CoverageProblemError::Reason::kUnreachable
                 ? unreachableMessage(map_path, e.unreachableCells(), e.freeCells(), robots == 1)
                 : map_path + ": " + e.what();
    return false;
  }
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
