// Reusable assertions on navigation-graph paths (house style: checkers returning AssertionResult).
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {

/// Success when `path` goes from `from` to `to` over vertices of `graph`, consecutive ones adjacent.
testing::AssertionResult isValidPath(const NavigationGraph& graph, const std::vector<VertexId>& path, VertexId from,
                                     VertexId to);

/// Success when isValidPath holds and the path has exactly `moves` moves (len - 1).
testing::AssertionResult isShortestPath(const NavigationGraph& graph, const std::vector<VertexId>& path, VertexId from,
                                        VertexId to, int moves);

}  // namespace swarm_coverage
