/// @file coverage_report.h
/// The result JSON of plan and online runs (interfaces.md, "Result JSON").
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {

/// One robot's part of a result.
struct RobotResult {
  int id = 0;
  VertexId start = 0;
  Path path;  ///< start first; offline plans end at the start too
};

/// Everything a result JSON holds. Metrics and coverage are derived from the paths by makeCoverageReport,
/// so the file is always true to its paths.
struct CoverageReport {
  std::string map_file;
  int width = 0;
  int height = 0;
  int free_cells = 0;  ///< free cells of the map file, unreachable ones included
  std::string algorithm;
  std::vector<RobotResult> robots;
  PathMetrics metrics;
  int lower_bound = 0;           ///< a proven lower bound on max_length (see lower_bound_kind)
  std::string lower_bound_kind;  ///< which bound, e.g. "closed-walk: max(even ceil((|V|-k)/N + 1), 2 max_v min_i d)"
  int min_visits = 1;
  bool complete = false;
  double runtime_s = 0.0;
  int unreachable_cells = -1;  ///< written only when >= 0 (runs with --allow-unreachable); see addUnreachableCells
  /// Extra top-level fields as (key, already-serialised JSON value); written after the standard ones.
  std::vector<std::pair<std::string, std::string>> extra;
};

/// Fills map size, free cells, metrics and the coverage verdict (eq. 5.1 with `min_visits`) from the paths.
CoverageReport makeCoverageReport(const NavigationGraph& graph, const std::string& map_file,
                                  const std::string& algorithm, std::vector<RobotResult> robots, int min_visits);

/// For a run that covers only the part of the map its starts reach (--allow-unreachable): `report` was made on
/// that part (blockUnreachable), so its free_cells counts the reachable cells only. Records `unreachable` and
/// adds it back to free_cells, which thus always counts the map file's free cells ("map" of interfaces.md).
/// @throw std::invalid_argument for unreachable < 0 or a second call.
void addUnreachableCells(CoverageReport* report, int unreachable);

/// Serialises a report as the result JSON of interfaces.md (one line, then a newline).
std::string toJson(const CoverageReport& report);

}  // namespace swarm_coverage
