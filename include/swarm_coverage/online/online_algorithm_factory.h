/// @file online_algorithm_factory.h
/// Picks an online coverage algorithm by its command-line name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/online/online_algorithm.h"

namespace swarm_coverage {

/// The algorithm named `name` ("nc", "lrta", "ec", "pg"; PatrolGRAPH* with uniform P).
/// @throw std::invalid_argument for an unknown name.
std::unique_ptr<OnlineCoverageAlgorithm> makeOnlineAlgorithm(const std::string& name, const NavigationGraph& graph);

/// The names makeOnlineAlgorithm accepts.
std::vector<std::string> onlineAlgorithmNames();

}  // namespace swarm_coverage
