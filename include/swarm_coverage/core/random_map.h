/// @file random_map.h
/// Random grid maps of thesis chapter 5 with an obstacle index omega, and their classification.
#pragma once

#include <cstdint>

#include "swarm_coverage/core/grid_map.h"

namespace swarm_coverage {

/// Default target fraction of blocked cells for omega 1..3 maps.
constexpr double kDefaultObstacleFraction = 0.25;

/// Number of internal holes of `map`: 8-connected components of blocked cells that touch no map border.
/// With 4-connected free space this is the topological dual of a hole in the free region (the free region
/// surrounds such a component completely).
int countInternalHoles(const GridMap& map);

/// True when `map` has at least one internal hole (see countInternalHoles).
bool hasInternalHoles(const GridMap& map);

/// The obstacle index omega of thesis chapter 5 that `map` satisfies, or -1 when none applies. All classes
/// require at least one free cell and exactly one connected component of free cells (4-connected);
/// delta(G) is NavigationGraph::minDegree():
///  - 0: no obstacle at all;
///  - 1: at least one obstacle, no internal hole, delta(G) = 2;
///  - 2: at least one internal hole (so an obstacle), delta(G) = 2;
///  - 3: at least one internal hole, delta(G) = 1 (a dead end).
/// (A grid graph always has a vertex of degree <= 2, so delta(G) >= 2 means delta(G) = 2.)
int omegaOf(const GridMap& map);

/// Generates a random width x height map of obstacle index `omega` (see omegaOf), reproducibly: the same
/// (omega, width, height, seed, obstacle_fraction) gives the same map on every platform (SeededRandom of
/// seeded_random.h only).
///
/// Method: start from the free grid (omega 2 and 3: block one random cell away from the border, the seed of an
/// internal hole), then visit the cells in a random order (repeated in new random orders while progress is
/// made) and block each one if the invariants stay true, until round(obstacle_fraction * cells) cells are
/// blocked. Invariants: the free region stays connected; omega 1: no internal hole appears; omega 2, 3: at least
/// one internal hole remains; omega 1, 2: every free vertex keeps degree >= 2. For omega 3, if no dead end has
/// appeared, one more cell next to a degree-2 vertex is blocked to create one. The result is checked with
/// omegaOf; on failure generation restarts from the free grid with the RNG where it is.
/// The constraints can stop the insertion before the target, so the fraction reached may be lower; omega 1..3
/// maps always have at least one obstacle. omega 0 returns the free grid (seed and fraction unused).
///
/// @throw std::invalid_argument if omega is not in 0..3, width or height < 4, or obstacle_fraction is not in
/// [0, 1). @throw std::runtime_error if no map is found in 1000 restarts (not observed for the sizes tested).
GridMap generateRandomMap(int omega, int width, int height, std::uint64_t seed,
                          double obstacle_fraction = kDefaultObstacleFraction);

}  // namespace swarm_coverage
