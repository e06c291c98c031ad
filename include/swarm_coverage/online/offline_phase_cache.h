/// @file offline_phase_cache.h
/// A disk cache of PatrolGRAPH*'s offline phase (thesis §3.4.1, issue 16): the optimised P of one map and
/// one set of options, so that a second run on the same map (the CLI, each quadPatrolGRAPH node) reads it
/// instead of recomputing it.
#pragma once

#include <string>
#include <vector>

#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/online/transition_matrix.h"

namespace swarm_coverage {

/// The cache folder used when none is given: $SWARM_COVERAGE_CACHE_DIR, else
/// $XDG_CACHE_HOME/swarm_coverage/offline-phase, else $HOME/.cache/swarm_coverage/offline-phase; "" (no
/// cache) when none of these variables is set.
std::string defaultOfflinePhaseCacheDir();

/// The cache key: 16 hex digits of a 64-bit FNV-1a hash over a format version, the grid size, every cell's
/// free/blocked state, the target weights and the options that change the result (epsilon, method,
/// certificate tolerance, and for the projected gradient its budget and tolerance).
std::string offlinePhaseCacheKey(const NavigationGraph& graph, const std::vector<double>& target,
                                 const TransitionOptimizerOptions& options);

/// Outcome of optimizeTransitionMatrixCached.
struct CachedOfflinePhase {
  TransitionOptimizationResult result;  ///< as computed (its `seconds` is the time of the computation)
  bool from_cache = false;              ///< read from the cache instead of computed
  std::string file;                     ///< the cache's matrix file (KEY.ptm), "" without a cache folder
  std::string warning;                  ///< non-empty when the cache could not be read or written
};

/// optimizeTransitionMatrix with a cache in `cache_dir` ("" = no cache): reads KEY.ptm (the matrix, in
/// saveTransitionMatrix's format) and KEY.result (method, residual, bound, ... as "name value" lines) when
/// both are there and valid for `graph`; otherwise computes and writes both atomically (creating the
/// folder). A cache that cannot be read or written is not an error: the result is computed and `warning`
/// says why the cache was not used.
/// @throw as optimizeTransitionMatrix.
CachedOfflinePhase optimizeTransitionMatrixCached(const NavigationGraph& graph, const std::vector<double>& target,
                                                  const TransitionOptimizerOptions& options,
                                                  const std::string& cache_dir);

}  // namespace swarm_coverage
