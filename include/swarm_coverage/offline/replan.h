/// @file replan.h
/// Replanning after a robot failure (issue 5; the thesis's kernelNode never did this): the vertices nobody has
/// visited yet are shared among the surviving robots, each starting from where it is now.
#pragma once

#include <vector>

#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/offline/shortest_path_source.h"

namespace swarm_coverage {

/// Where a surviving robot is and where its walk must end.
struct ReplanRobot {
  VertexId current = 0;  ///< the vertex the robot is at now (its new walk starts here)
  VertexId home = 0;     ///< its start s_i: with return_home the new walk ends here (closed plans, thesis ch. 4)
};

/// Walks for the surviving robots that together visit every vertex of `targets`.
///
/// Robot i's walk starts at robots[i].current and, with `return_home`, ends at robots[i].home (so its whole
/// flight stays a closed walk from s_i); without, it ends at the last vertex it visits. Construction: the
/// greedy insertion of thesis Algorithm 6 on sequences of inserted vertices, as the Floyd–Warshall planner of
/// §4.5. The tours start as (current_i, home_i) (or (current_i) when open); at each step the triple
/// <v, i, p> with the smallest tentative length l_i^tent (= the smallest increment of eq. 4.4) is applied,
/// ties to the smallest v, then i, then p; only v leaves the target set. Finally each tour is expanded into a
/// walk by shortest walks between consecutive vertices (post-insertion, expandTour). Targets equal to a
/// robot's current vertex are visited already and skipped.
///
/// Cost O(|T|^2 (N + |P|)) distance queries for |T| targets and tours of |P| vertices (fine for the few
/// hundred vertices a failed robot leaves behind).
/// @throw std::invalid_argument for no robots, a current, home or target that is not a vertex of `graph`, a
/// home that robot i cannot reach, or a target that no robot can reach (and return home from, with return_home).
std::vector<Path> replanWalks(const NavigationGraph& graph, const ShortestPathSource& paths,
                              const std::vector<ReplanRobot>& robots, const std::vector<VertexId>& targets,
                              bool return_home = true);

/// The free vertices of `graph` that appear in none of `flown` (the walks flown so far), in increasing id order.
/// @throw std::out_of_range for an id outside the grid.
std::vector<VertexId> unvisitedVertices(const NavigationGraph& graph, const std::vector<Path>& flown);

}  // namespace swarm_coverage
