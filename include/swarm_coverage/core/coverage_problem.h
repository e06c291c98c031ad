/// @file coverage_problem.h
/// The map and starts of one coverage run, loaded and checked the one way the `coverage` CLI (plan, robots,
/// online) and the ROS nodes share (interfaces.md: the default start, "Unreachable cells"). Each interface words
/// the refusals for its users (CLI options vs node parameters) from the typed CoverageProblemError.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {

/// What the robots are to cover, and from where.
struct CoverageProblem {
  NavigationGraph graph;         ///< the map's graph, with the cells unreachable from the starts blocked
  std::vector<VertexId> starts;  ///< one per robot
  int free_cells = 0;            ///< free cells of the whole map file (unreachable ones included)
  int unreachable_cells = 0;     ///< free cells not reachable from the starts (> 0 only with allow_unreachable)
};

/// A coverage problem that cannot be set up. what() is the bare reason (e.g. validateStarts' message); callers
/// add the file or parameter name their users know.
class CoverageProblemError : public std::runtime_error {
 public:
  enum class Reason {
    kNoFreeCell,   ///< the map has no free cell
    kStartCount,   ///< the listed starts are neither one for all robots nor one per robot (expandStarts)
    kBadStart,     ///< a start is outside the grid or on an obstacle (validateStarts)
    kUnreachable,  ///< free cells are unreachable from the starts and that was not allowed
  };
  CoverageProblemError(Reason reason, const std::string& what, int unreachable_cells = 0, int free_cells = 0)
      : std::runtime_error(what), reason_(reason), unreachable_cells_(unreachable_cells), free_cells_(free_cells) {}
  Reason reason() const { return reason_; }
  /// kUnreachable: how many free cells the starts cannot reach, of freeCells().
  int unreachableCells() const { return unreachable_cells_; }
  int freeCells() const { return free_cells_; }

 private:
  Reason reason_;
  int unreachable_cells_;
  int free_cells_;
};

/// A rule that picks `robots` starts on a graph when none is listed (e.g. the offline planners'
/// farthestPointStarts). Empty: every robot at the first free cell in id order (interfaces.md's default).
using StartChooser = std::function<std::vector<VertexId>(const NavigationGraph& graph, int robots)>;

/// The start of each of `robots` robots on `graph`: `listed` expanded by expandStarts (one id for all robots or
/// one per robot); none listed: `choose(graph, robots)`, or every robot at the first free cell when `choose` is
/// empty. Every start is checked to be a free cell.
/// @throw CoverageProblemError (kNoFreeCell: nothing listed and no free cell; kStartCount; kBadStart);
/// std::invalid_argument for robots < 1.
std::vector<VertexId> settleStarts(const NavigationGraph& graph, const std::vector<VertexId>& listed, int robots,
                                   const StartChooser& choose = StartChooser());

/// The problem on `graph` (the map file's whole graph): settles the starts (settleStarts) and counts the free
/// cells they cannot reach; with `allow_unreachable` those cells are blocked (blockUnreachable), else refused.
/// @throw CoverageProblemError (kNoFreeCell for a graph without vertices, then as settleStarts, kUnreachable);
/// std::invalid_argument for robots < 1.
CoverageProblem makeCoverageProblem(NavigationGraph graph, const std::vector<VertexId>& listed, int robots,
                                    bool allow_unreachable, const StartChooser& choose = StartChooser());

/// makeCoverageProblem on the map file `map_path` (loadMap, any supported format).
/// @throw MapFormatError when the map cannot be read; as makeCoverageProblem otherwise.
CoverageProblem loadCoverageProblem(const std::string& map_path, const std::vector<VertexId>& listed, int robots,
                                    bool allow_unreachable, const StartChooser& choose = StartChooser());

}  // namespace swarm_coverage
