/// @file shortest_paths.h
/// Shortest paths on the navigation graph (thesis 1.4, 4.5): BFS one-to-all, Floyd–Warshall all-pairs for
/// small or weighted graphs, and a cached DistanceOracle for large unit-cost maps.
#pragma once

#include "swarm_coverage/core/bfs_distances.h"
#include "swarm_coverage/core/distance_oracle.h"
#include "swarm_coverage/core/floyd_warshall.h"
