// Shared check of the work-capped tour moves that planImproved calls (local_search.h, tour_annealing.h).
#pragma once

#include <functional>
#include <vector>

#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/offline/shortest_path_source.h"

namespace swarm_coverage {
namespace testing_support {

/// A work-capped move (`cap` trials) of the tours of a plan, as planImproved calls it.
using CappedMove = std::function<void(std::vector<Path>*, const AllPairsPaths&, long cap)>;

/// On each map, from the greedy plan of three spread starts: the move keeps a valid coverage, a larger cap is never
/// longer, one cap gives one result, and the largest cap (`caps.back()`) shortens the longest tour on at least
/// `min_shortened` of the maps.
void expectCoverageKeptMonotoneAndReproducible(const std::vector<GridMap>& maps, const CappedMove& move,
                                               const std::vector<long>& caps = {0, 2, 8, 40, 400},
                                               int min_shortened = 2);

}  // namespace testing_support
}  // namespace swarm_coverage
