/// @file experiment.h
/// The experiments of thesis chapter 5 for the online algorithms: Sets 1-4 (Tables 5.2-5.5), the single-robot
/// Table 5.1 and the robot-count sweep of §5.2, each configuration run on many seeded samples; and the set
/// "maps" (issue 16): the same algorithms on fixed map files (city and Moving AI maps), sampled over seeds.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/online/experiment_statistics.h"
#include "swarm_coverage/online/transition_matrix.h"

namespace swarm_coverage {

/// One configuration of chapter 5 (one table row for one algorithm).
struct ExperimentConfiguration {
  std::string algorithm;  ///< "nc", "lrta", "ec", "pg" (pg: offline phase run on every map, see ExperimentOptions)
  std::string set;        ///< "1".."4" (Sets 1-4), "single" (Table 5.1), "sweep" (§5.2), "maps" (map files)
  int size = 6;           ///< the map is size x size cells (set "maps": 0, unused)
  int omega = 1;          ///< obstacle index of the map (0: free grid), see omegaOf (set "maps": -1, unused)
  int robots = 3;         ///< number of robots
  int min_visits = 1;     ///< coverage target c of eq. 5.1
  /// LRTA* with one robot only: stop when min_v c_LRTA(v) >= min_visits instead of on true visits (eq. 5.1).
  /// Not the thesis's stated rule; the rule its Table 5.1 LRTA* values (79 and 160 for c = 5 and 10 on 16
  /// cells, at or below the 16c - 1 moves that c true visits of every cell need) point to. Set "single_lrta_values".
  bool lrta_value_stopping = false;
  /// Set "maps": the map file (any format loadMap reads), of which the part reachable from its first free
  /// cell is covered (fixedMapOf). Empty for the generated maps of the other sets.
  std::string map_file = std::string();
};

/// How the experiments are run.
struct ExperimentOptions {
  int samples = 50;               ///< samples per configuration (>= 1; >= 2 for a confidence interval)
  std::uint64_t seed = 1;         ///< base seed; every sample's seeds derive from it (sampleMapSeed, sampleRunSeed)
  long long max_steps = 1000000;  ///< budget of one run: steps (synchronous) or time units (asynchronous)
  /// 0: synchronous steps (SimulationOptions::Mode::kSynchronous). > 0: asynchronous mode with this move-time
  /// jitter (a move lasts U[1 - j, 1 + j]; perfect channel), so robots drift apart as in continuous time.
  double move_time_jitter = 0.0;
  /// pg: run the offline phase (optimizeTransitionMatrix with `offline`) on every sample map; false = uniform P
  /// (which makes exactly Edge Counting's choices, see PatrolGraphStar).
  bool optimise_pg = true;
  TransitionOptimizerOptions offline;  ///< options of the offline phase
  /// Set "maps": the disk cache of the offline phase (optimizeTransitionMatrixCached; the P that `coverage online
  /// --allow-unreachable --offline-cache DIR` computes for the same map and options); "" = none.
  std::string offline_cache_dir;
};

/// The result of one configuration over its samples. Lengths are in moves (pathLength: a path of k vertices
/// has length k - 1), summarised over the COMPLETED samples only (all of them unless the budget ran out).
struct ExperimentRow {
  ExperimentConfiguration config;
  int samples = 0;                        ///< samples run
  int completed = 0;                      ///< samples whose coverage completed (eq. 5.1) within the budget
  SampleSummary max_length;               ///< max_i l_i
  SampleSummary total_length;             ///< sum_i l_i
  SampleSummary std_length;               ///< sigma(l_i), population standard deviation (PathMetrics)
  SampleSummary steps;                    ///< synchronous steps until coverage (asynchronous: decisions taken)
  SampleSummary free_cells;               ///< |V| of the sample maps
  double mean_pg_residual = 0.0;          ///< pg with offline phase: mean ||lambda* - lambda(P)||_2, else 0
  double mean_pg_uniform_residual = 0.0;  ///< the same for the uniform P (pg only)
  double pg_certified = 0.0;              ///< pg with offline phase: fraction of samples whose P is certified
};

/// Seed of the map of sample `k` for a size x size map of index omega: depends on (seed, size, omega, k)
/// only, so every algorithm, robot count and min c sees the same k-th map (a paired comparison).
std::uint64_t sampleMapSeed(std::uint64_t seed, int size, int omega, int k);
/// Seed of the simulation (tie-breaking, SimulationOptions::seed) of sample k: depends on (seed, k) only.
std::uint64_t sampleRunSeed(std::uint64_t seed, int k);

/// The map of sample k: generateRandomMap(omega, size, size, sampleMapSeed(...)) (the free grid for omega 0);
/// for set "maps" (config.map_file set) fixedMapOf(config.map_file), the same for every k.
/// @throw as fixedMapOf for a map file.
GridMap sampleMap(const ExperimentConfiguration& config, std::uint64_t seed, int k);

/// The map file `file` (loadMap) with every free cell that its first free cell (lowest id) cannot reach
/// blocked: the part `coverage online --allow-unreachable` covers from its default start.
/// @throw MapFormatError when the file cannot be read; std::invalid_argument when it has no free cell.
GridMap fixedMapOf(const std::string& file);

/// Every configuration of chapter 5, for each algorithm in `algorithms`, in table order:
///  - Set 1: omega 1, 3 robots, min c 1, size 4, 6, 8;  Set 2: size 6, 3 robots, min c 1, omega 1, 2, 3;
///  - Set 3: size 6, omega 1, min c 1, 2, 4, 6 robots;   Set 4: size 6, omega 1, 3 robots, min c 10, 5, 2, 1
///    (the parameters held fixed are those of Tables 5.2-5.5);
///  - single: Table 5.1, 1 robot, 4x4 free grid (omega 0), min c 10, 5, 2, 1; for lrta also the same rows with
///    lrta_value_stopping, set "single_lrta_values";
///  - sweep: §5.2, 1..10 robots on 5x5, 10x10, 15x15 free grids, min c 1.
/// @throw std::invalid_argument for an unknown algorithm name.
std::vector<ExperimentConfiguration> chapter5Configurations(const std::vector<std::string>& algorithms);

/// Set "maps" (issue 16): for each algorithm, map file, robot count and min c (nested in that order), one
/// configuration with size 0 and omega -1. The files are not read here.
/// @throw std::invalid_argument for an unknown algorithm name or an empty map file name.
std::vector<ExperimentConfiguration> fixedMapConfigurations(const std::vector<std::string>& algorithms,
                                                            const std::vector<std::string>& map_files,
                                                            const std::vector<int>& robots,
                                                            const std::vector<int>& min_visits);

/// Runs configurations; caches PatrolGRAPH*'s optimised P per distinct map, so free grids and maps shared
/// between sets are optimised once, and the map files of set "maps" (read once each).
class OnlineExperimentRunner {
 public:
  /// @throw std::invalid_argument if options.samples < 1, options.max_steps < 1 or the jitter is outside [0, 1).
  explicit OnlineExperimentRunner(const ExperimentOptions& options);

  /// Runs `config` on options.samples samples. Sample k: map sampleMap(config, seed, k) (set "maps": the same
  /// map, so only the simulation seed differs between samples); every robot starts
  /// at the map's first free cell (lowest vertex id, the corner cell 0 on free grids, as in appendix A);
  /// simulation (synchronous, or asynchronous with options.move_time_jitter) with seed sampleRunSeed(seed, k)
  /// until eq. 5.1 holds with config.min_visits.
  /// Deterministic: the same options and configuration give the same row.
  /// With config.lrta_value_stopping, the single robot is a CoverageAgent (tie-breaking seed
  /// robotSeed(sampleRunSeed(seed, k), 0), as robot 0 of the simulator) stepped until every c_LRTA(v) >= min c.
  /// @throw std::invalid_argument for a bad configuration (unknown algorithm, robots or min_visits < 1, size < 4,
  /// omega outside 0..3, lrta_value_stopping without lrta and one robot); as fixedMapOf for a map file.
  ExperimentRow run(const ExperimentConfiguration& config);

  /// PatrolGRAPH*'s optimised P for `map` (computed once per distinct map; with `from_disk_cache` read from or
  /// written to options.offline_cache_dir when that is set). @throw as optimizeTransitionMatrix.
  const TransitionOptimizationResult& optimisedMatrix(const GridMap& map, bool from_disk_cache = false);

  const ExperimentOptions& options() const { return options_; }

 private:
  /// sampleMap, with the map files read once.
  GridMap mapOfSample(const ExperimentConfiguration& config, int k);

  ExperimentOptions options_;
  std::map<std::string, TransitionOptimizationResult> matrices_;  // by map cells
  std::map<std::string, GridMap> fixed_maps_;                     // set "maps": by file name
};

/// Mean true visit count per cell id (blocked cells 0) after `steps` synchronous steps of `algorithm` with
/// `robots` robots all starting at `start`, over `samples` runs with seeds sampleRunSeed(seed, 0..samples-1)
/// (the run is not stopped by coverage: it lasts exactly `steps` steps). For count-map heat maps, thesis
/// Figs. 3.2-3.5. `transition` is used for "pg" only (null: uniform P).
/// @throw std::invalid_argument for an unknown algorithm, a start that is not a free cell, steps < 0 or
/// samples < 1.
std::vector<double> meanCountMap(const GridMap& map, const std::string& algorithm, int robots, VertexId start,
                                 long long steps, int samples, std::uint64_t seed,
                                 const TransitionMatrix* transition = nullptr);

/// CSV header matching experimentCsvLine.
std::string experimentCsvHeader();
/// One CSV line (no newline) of `row`: algorithm,set,size,omega,robots,min_c,samples,completion_rate, then mean
/// and ci95 of max, total and std lengths, mean steps, mean free cells, the pg residuals, then the sample
/// standard deviations of max, total and std lengths, the map file's base name (empty for generated maps) and
/// the fraction of pg samples with a certified P.
std::string experimentCsvLine(const ExperimentRow& row);
/// `row` as one JSON object.
std::string experimentJson(const ExperimentRow& row);

}  // namespace swarm_coverage
