#include "swarm_coverage/core/coverage_problem.h"

#include <utility>

#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/vertex_list.h"

namespace swarm_coverage {

std::vector<VertexId> settleStarts(const NavigationGraph& graph, const std::vector<VertexId>& listed, int robots,
                                   const StartChooser& choose) {
  if (robots < 1) throw std::invalid_argument("settleStarts: robots must be at least 1");
  std::vector<VertexId> starts;
  if (!listed.empty()) {
    std::string error;
    if (!expandStarts(listed, robots, &starts, &error))
      throw CoverageProblemError(CoverageProblemError::Reason::kStartCount, error);
  } else if (choose) {
    starts = choose(graph, robots);
  } else {
    if (graph.vertices().empty())
      throw CoverageProblemError(CoverageProblemError::Reason::kNoFreeCell, "the map has no free cell");
    starts.assign(static_cast<std::size_t>(robots), graph.vertices().front());
  }
  int unreachable = 0;
  const std::string defect = validateStarts(graph, starts, &unreachable);
  if (!defect.empty()) throw CoverageProblemError(CoverageProblemError::Reason::kBadStart, defect);
  return starts;
}

CoverageProblem makeCoverageProblem(NavigationGraph graph, const std::vector<VertexId>& listed, int robots,
                                    bool allow_unreachable, const StartChooser& choose) {
  if (graph.vertexCount() == 0)
    throw CoverageProblemError(CoverageProblemError::Reason::kNoFreeCell, "the map has no free cell");
  CoverageProblem problem;
  problem.starts = settleStarts(graph, listed, robots, choose);
  problem.free_cells = graph.vertexCount();
  validateStarts(graph, problem.starts, &problem.unreachable_cells);
  if (problem.unreachable_cells > 0) {
    if (!allow_unreachable)
      throw CoverageProblemError(CoverageProblemError::Reason::kUnreachable,
                                 std::to_string(problem.unreachable_cells) + " of " +
                                     std::to_string(problem.free_cells) + " free cells are unreachable from the starts",
                                 problem.unreachable_cells, problem.free_cells);
    graph = NavigationGraph(blockUnreachable(graph, problem.starts));
  }
  problem.graph = std::move(graph);
  return problem;
}

CoverageProblem loadCoverageProblem(const std::string& map_path, const std::vector<VertexId>& listed, int robots,
                                    bool allow_unreachable, const StartChooser& choose) {
  return makeCoverageProblem(NavigationGraph(loadMap(map_path)), listed, robots, allow_unreachable, choose);
}

}  // namespace swarm_coverage
