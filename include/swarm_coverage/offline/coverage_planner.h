/// @file coverage_planner.h
/// One entry point to the offline planners (thesis ch. 4 and their extensions), picked by name.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/offline/lower_bound.h"
#include "swarm_coverage/offline/vrp_greedy.h"

namespace swarm_coverage {

/// The offline planners.
enum class PlannerAlgorithm {
  kGreedyNearestNeighbour,   ///< "greedy-nn": VRP Greedy Nearest Neighbour (§4.3)
  kGreedyAStar,              ///< "greedy-astar": VRP Greedy A* (§4.4)
  kGreedyFloydWarshall,      ///< "greedy-fw": VRP Greedy with Floyd–Warshall, faithful (§4.5)
  kGreedyFloydWarshallFast,  ///< "greedy-fw-fast": the same result, incremental
  kImproved,                 ///< "improved": an anytime local search (local_search.h) from greedy-fw-fast
                             ///< and, for several robots, also from a partition-first plan and from one
                             ///< tour split at the starts (tour_split.h); the best plan so far is kept
                             ///< (coverage_planner.cpp, planImproved); one robot on a free rectangle gets
                             ///< its optimal walk at once (rectangle_tour.h)
  kPartition,                ///< "partition": partition-first for large maps (partition_planner.h)
};

/// The `--algorithm` name of a planner.
std::string algorithmName(PlannerAlgorithm algorithm);
/// Parses an `--algorithm` name; false when unknown.
bool parseAlgorithm(const std::string& name, PlannerAlgorithm* algorithm);
/// All names, in the order of the enum (for help texts).
std::vector<std::string> algorithmNames();

/// Maps up to this many vertices are planned with all-pairs matrices ("improved" by default); larger ones
/// are partitioned.
constexpr int kMaxAllPairsVertices = 5000;

/// The best planner for a map of `vertex_count` free cells: "improved" up to kMaxAllPairsVertices, else
/// "partition".
PlannerAlgorithm defaultAlgorithm(int vertex_count);

/// Options common to the planners.
struct PlannerOptions {
  double time_limit_s = 5.0;  ///< budget of the improving planners [s] (the greedy ones ignore it); they search
                              ///< until it ends unless the plan meets the bound or stalls near it. For
                              ///< `improved` a larger budget never gives a longer plan (same seed), whatever the
                              ///< load: only its outer loop is timed (coverage_planner.cpp, planImproved)
  std::uint32_t seed = 1;     ///< seed of the local search's perturbation
  long max_steps = -1;        ///< cap on the steps of `improved`'s anytime sequence, or on `partition`'s anytime
                              ///< cycles (PartitionOptions::max_cycles) (-1: none); with a cap the budget does
                              ///< not reach, the plan depends only on the seed and the cap
};

/// A plan with its lower bound.
struct CoveragePlanResult {
  PlannerAlgorithm algorithm = PlannerAlgorithm::kImproved;
  OfflinePlan plan;
  CoverageLowerBound lower_bound;  ///< closedWalkLowerBound of the same instance
  double distances_s = 0.0;        ///< wall time building the distance source the planner uses [s]
  double planner_s = 0.0;          ///< wall time of the planner itself (greedy + local search) [s]
  double lower_bound_s = 0.0;      ///< wall time of the lower bound (and its distances when not shared) [s]
};

/// Plans closed coverage walks for robots at `starts` with `algorithm` and computes the lower bound.
/// Vertices no start reaches are not covered (status kStuck); block them first (blockUnreachable) to plan
/// the reachable part. "greedy-fw" and the matrix-based planners need at most kMaxAllPairsVertices vertices.
/// @throw std::invalid_argument for no starts, a start that is not a vertex, or a map too large for the
/// chosen planner.
CoveragePlanResult planCoverage(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                                PlannerAlgorithm algorithm, const PlannerOptions& options = PlannerOptions());

}  // namespace swarm_coverage
