// Reusable checks of offline plans (house style: checkers returning testing::AssertionResult).
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {
namespace testing_support {

/// Success when there is one walk per start, each a walk on `graph` that starts and ends at its start
/// (a single vertex {s} counts as closed), and together they visit every free vertex of `graph`.
testing::AssertionResult isValidClosedCoverage(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                                               const std::vector<Path>& walks);

/// Success when every walk is a valid closed walk from its start (coverage not required).
testing::AssertionResult areClosedWalks(const NavigationGraph& graph, const std::vector<VertexId>& starts,
                                        const std::vector<Path>& walks);

/// A grid from text rows: '.' free, '#' blocked.
GridMap gridFromRows(const std::vector<std::string>& rows);

}  // namespace testing_support
}  // namespace swarm_coverage
