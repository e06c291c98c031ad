/// @file coverage_problem.h
/// The CLI's wording of the one coverage-problem loader (core/coverage_problem.h) for `plan`, `robots` and
/// `online` (interfaces.md: the default start, "Unreachable cells").
#pragma once

#include <string>
#include <vector>

#include "swarm_coverage/core/coverage_problem.h"

namespace swarm_coverage {
namespace tools {

/// loadCoverageProblem for the CLI: `starts` (one per robot, as parsed from --start/--starts) when given, else
/// `robots` farthest-point starts (farthestPointStarts) when `spread_starts`, else every robot at the first free
/// cell in id order. Returns false with `error` set (a message for `error: ...`, naming the map file) when the
/// map cannot be read or has no free cell, a start is not a free cell, or free cells are unreachable from the
/// starts and `allow_unreachable` is false; `problem` is then unspecified.
bool loadCoverageProblemForCli(const std::string& map_path, int robots, const std::vector<VertexId>& starts,
                               bool spread_starts, bool allow_unreachable, CoverageProblem* problem,
                               std::string* error);

/// `MAP: K of N free cells are unreachable from the start(s) (pass --allow-unreachable to cover only the
/// reachable part)`, the refusal of interfaces.md; `one_start` says "start" instead of "starts".
std::string unreachableMessage(const std::string& map_path, int unreachable, int free_cells, bool one_start);

}  // namespace tools
}  // namespace swarm_coverage
