// The chapter-5 experiment runner on a few samples: consistent rows, seeded reproducibility, count maps.
#include "swarm_coverage/online/experiment.h"

#include <dirent.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>
#include <stdexcept>

#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/core/random_map.h"
#include "swarm_coverage/online/offline_phase_cache.h"
#include "common/test_folders.h"

namespace swarm_coverage {
namespace {

ExperimentOptions fewSamples(std::uint64_t seed = 3) {
  ExperimentOptions o;
  o.samples = 6;
  o.seed = seed;
  return o;
}

TEST(Chapter5Configurations, FollowsTheThesisTables) {
  const std::vector<ExperimentConfiguration> c = chapter5Configurations({"nc"});
  ASSERT_EQ(c.size(), 3u + 3u + 3u + 4u + 4u + 30u);
  ASSERT_EQ(chapter5Configurations({"lrta"}).size(), c.size() + 4);  // + single_lrta_values
  // Set 1: sizes 4, 6, 8 with omega 1, 3 robots, min c 1.
  EXPECT_EQ(c[0].set, "1");
  EXPECT_EQ(c[0].size, 4);
  EXPECT_EQ(c[2].size, 8);
  EXPECT_EQ(c[2].omega, 1);
  EXPECT_EQ(c[2].robots, 3);
  // Set 2: omega 1..3 on 6x6; Set 3: 2, 4, 6 robots; Set 4: min c 10, 5, 2, 1 (table order).
  EXPECT_EQ(c[5].set, "2");
  EXPECT_EQ(c[5].omega, 3);
  EXPECT_EQ(c[8].set, "3");
  EXPECT_EQ(c[8].robots, 6);
  EXPECT_EQ(c[9].set, "4");
  EXPECT_EQ(c[9].min_visits, 10);
  EXPECT_EQ(c[12].min_visits, 1);
  // Table 5.1: one robot, 4x4 free grid.
  EXPECT_EQ(c[13].set, "single");
  EXPECT_EQ(c[13].robots, 1);
  EXPECT_EQ(c[13].omega, 0);
  EXPECT_EQ(c[13].size, 4);
  // §5.2: 1..10 robots on 5, 10, 15.
  EXPECT_EQ(c[17].set, "sweep");
  EXPECT_EQ(c[17].robots, 1);
  EXPECT_EQ(c[26].robots, 10);
  EXPECT_EQ(c.back().size, 15);
  EXPECT_EQ(chapter5Configurations({"nc", "lrta", "ec", "pg"}).size(), 4 * c.size() + 4);
  EXPECT_THROW(chapter5Configurations({"dfs"}), std::invalid_argument);
}

TEST(SampleMaps, HaveTheConfiguredObstacleIndexAndDifferBetweenSamples) {
  std::set<std::string> distinct;
  for (int omega = 1; omega <= 3; ++omega) {
    const ExperimentConfiguration c{"nc", "2", 6, omega, 3, 1};
    for (int k = 0; k < 4; ++k) {
      const GridMap map = sampleMap(c, 1, k);
      EXPECT_EQ(omegaOf(map), omega);
      std::string cells;
      for (VertexId id = 0; id < map.cellCount(); ++id) cells.push_back(map.isBlocked(id) ? '#' : '.');
      distinct.insert(cells);
    }
  }
  EXPECT_EQ(distinct.size(), 12u);
  EXPECT_NE(sampleMapSeed(1, 6, 1, 0), sampleMapSeed(2, 6, 1, 0));
  EXPECT_NE(sampleRunSeed(1, 0), sampleRunSeed(1, 1));
}

TEST(OnlineExperimentRunner, RowsAreConsistentForEveryAlgorithm) {
  OnlineExperimentRunner runner(fewSamples());
  for (const char* algorithm : {"nc", "lrta", "ec", "pg"}) {
    const ExperimentRow row = runner.run({algorithm, "1", 6, 1, 3, 2});
    SCOPED_TRACE(algorithm);
    EXPECT_EQ(row.samples, 6);
    EXPECT_EQ(row.completed, 6);  // completion rate 1
    EXPECT_EQ(row.max_length.n, 6);
    EXPECT_GT(row.max_length.mean, 0.0);
    EXPECT_LE(row.max_length.mean, row.total_length.mean);
    EXPECT_LE(row.total_length.mean, 3 * row.max_length.mean);
    EXPECT_GE(row.max_length.ci95_half, 0.0);
    EXPECT_GE(row.total_length.ci95_half, 0.0);
    EXPECT_GE(row.std_length.ci95_half, 0.0);
    // Synchronous steps end right after the covering move: lengths differ by at most one.
    EXPECT_LE(row.std_length.mean, 0.5);
    EXPECT_DOUBLE_EQ(row.steps.mean, row.max_length.mean);
    // Every sample needs 2 |V| visits from 3 robots: max >= (2 |V| - 3) / 3 (the start counts once).
    EXPECT_GE(row.max_length.mean, (2 * row.free_cells.mean - 3) / 3.0);
  }
}

TEST(OnlineExperimentRunner, PatrolGraphStarUsesTheOfflinePhase) {
  OnlineExperimentRunner runner(fewSamples());
  const ExperimentRow pg = runner.run({"pg", "single", 4, 0, 1, 2});
  EXPECT_LT(pg.mean_pg_residual, 1e-6);  // an obstacle-free 4x4 grid has an exact solution
  EXPECT_GT(pg.mean_pg_uniform_residual, 1e-2);
  ExperimentOptions uniform = fewSamples();
  uniform.optimise_pg = false;
  OnlineExperimentRunner uniform_runner(uniform);
  // With the uniform P, PatrolGRAPH* makes exactly Edge Counting's choices.
  const ExperimentRow pg_uniform = uniform_runner.run({"pg", "1", 6, 2, 3, 1});
  const ExperimentRow ec = uniform_runner.run({"ec", "1", 6, 2, 3, 1});
  EXPECT_DOUBLE_EQ(pg_uniform.max_length.mean, ec.max_length.mean);
  EXPECT_DOUBLE_EQ(pg_uniform.total_length.mean, ec.total_length.mean);
}

TEST(OnlineExperimentRunner, AsynchronousTimingSpreadsThePathLengths) {
  const ExperimentConfiguration c{"nc", "4", 6, 1, 3, 10};
  OnlineExperimentRunner synchronous(fewSamples());
  ExperimentOptions jittered = fewSamples();
  jittered.move_time_jitter = 0.3;
  OnlineExperimentRunner asynchronous(jittered);
  const ExperimentRow sync_row = synchronous.run(c), async_row = asynchronous.run(c);
  EXPECT_EQ(async_row.completed, 6);
  // Synchronous: 3 lengths within one move, population std <= sqrt(2) / 3 = 0.471.
  EXPECT_LE(sync_row.std_length.mean, 0.472);
  // With move times 1 +- 0.3 the robots drift apart over ~100 moves (measured ~1.3 on 100 samples).
  EXPECT_GT(async_row.std_length.mean, 0.6);
  EXPECT_GE(async_row.max_length.mean, (10 * async_row.free_cells.mean - 3) / 3.0);
  jittered.move_time_jitter = 1.0;
  EXPECT_THROW(OnlineExperimentRunner{jittered}, std::invalid_argument);
}

TEST(OnlineExperimentRunner, SingleRobotRowsHaveNoSpread) {
  OnlineExperimentRunner runner(fewSamples());
  const ExperimentRow row = runner.run({"nc", "single", 4, 0, 1, 1});
  EXPECT_DOUBLE_EQ(row.max_length.mean, row.total_length.mean);
  EXPECT_EQ(row.std_length.mean, 0.0);
  EXPECT_GE(row.max_length.mean, 15.0);  // 16 cells, one robot: at least 15 moves
}

TEST(OnlineExperimentRunner, LrtaValueStoppingEndsSoonerThanTrueVisits) {
  OnlineExperimentRunner runner(fewSamples());
  ExperimentConfiguration values{"lrta", "single_lrta_values", 4, 0, 1, 5, true};
  const ExperimentRow by_values = runner.run(values);
  const ExperimentRow by_visits = runner.run({"lrta", "single", 4, 0, 1, 5});
  EXPECT_EQ(by_values.completed, 6);
  EXPECT_EQ(by_values.std_length.mean, 0.0);
  // c_LRTA(v) >= 5 everywhere needs at least 15 moves (every cell left once) ...
  EXPECT_GE(by_values.max_length.mean, 15.0);
  // ... but LRTA values grow faster than visits: 5 visits of 16 cells need >= 79 moves, values fewer on average.
  EXPECT_GE(by_visits.max_length.mean, 79.0);
  EXPECT_LT(by_values.max_length.mean, by_visits.max_length.mean);
  values.algorithm = "nc";
  EXPECT_THROW(runner.run(values), std::invalid_argument);
  values.algorithm = "lrta";
  values.robots = 2;
  EXPECT_THROW(runner.run(values), std::invalid_argument);
}

TEST(OnlineExperimentRunner, ReproducibleFromTheSeed) {
  const ExperimentConfiguration c{"lrta", "3", 6, 1, 4, 1};
  OnlineExperimentRunner a(fewSamples(11)), b(fewSamples(11)), other(fewSamples(12));
  const std::string line = experimentCsvLine(a.run(c));
  EXPECT_EQ(line, experimentCsvLine(b.run(c)));
  EXPECT_NE(line, experimentCsvLine(other.run(c)));
  EXPECT_EQ(experimentJson(a.run(c)), experimentJson(b.run(c)));
}

TEST(OnlineExperimentRunner, IncompleteSamplesLowerTheCompletionRate) {
  ExperimentOptions o = fewSamples();
  o.max_steps = 3;  // far too few for 27 cells
  OnlineExperimentRunner runner(o);
  const ExperimentRow row = runner.run({"nc", "1", 6, 1, 3, 1});
  EXPECT_EQ(row.completed, 0);
  EXPECT_EQ(row.max_length.n, 0);
}

TEST(OnlineExperimentRunner, RejectsBadConfigurations) {
  OnlineExperimentRunner runner(fewSamples());
  EXPECT_THROW(runner.run({"dfs", "1", 6, 1, 3, 1}), std::invalid_argument);
  EXPECT_THROW(runner.run({"nc", "1", 6, 1, 0, 1}), std::invalid_argument);
  EXPECT_THROW(runner.run({"nc", "1", 6, 1, 3, 0}), std::invalid_argument);
  EXPECT_THROW(runner.run({"nc", "1", 3, 1, 3, 1}), std::invalid_argument);
  EXPECT_THROW(runner.run({"nc", "1", 6, 4, 3, 1}), std::invalid_argument);
  ExperimentOptions none = fewSamples();
  none.samples = 0;
  EXPECT_THROW(OnlineExperimentRunner{none}, std::invalid_argument);
}

TEST(MeanCountMap, CountsEveryMoveOfAFixedNumberOfSteps) {
  const GridMap map(5, 5);
  const VertexId start = map.idOf(2, 0);
  const std::vector<double> zero = meanCountMap(map, "nc", 3, start, 0, 2, 1);
  EXPECT_EQ(zero[start], 3.0);  // each start counts once
  EXPECT_EQ(std::accumulate(zero.begin(), zero.end(), 0.0), 3.0);
  for (const char* algorithm : {"nc", "lrta", "ec", "pg"}) {
    const std::vector<double> mean = meanCountMap(map, algorithm, 3, start, 40, 4, 1);
    // 3 starts + 3 robots x 40 moves, whatever the algorithm (coverage does not stop the run).
    EXPECT_NEAR(std::accumulate(mean.begin(), mean.end(), 0.0), 3.0 + 3 * 40, 1e-9) << algorithm;
  }
  OnlineExperimentRunner runner(fewSamples());
  const TransitionOptimizationResult& optimised = runner.optimisedMatrix(map);
  EXPECT_EQ(&optimised, &runner.optimisedMatrix(map));  // cached
  const std::vector<double> pg = meanCountMap(map, "pg", 3, start, 40, 2, 1, &optimised.p);
  EXPECT_NEAR(std::accumulate(pg.begin(), pg.end(), 0.0), 123.0, 1e-9);
  GridMap blocked(5, 5);
  blocked.setBlocked(start, true);
  EXPECT_THROW(meanCountMap(blocked, "nc", 3, start, 10, 1, 1), std::invalid_argument);
  EXPECT_THROW(meanCountMap(map, "nc", 3, start, -1, 1, 1), std::invalid_argument);
  EXPECT_THROW(meanCountMap(map, "xx", 3, start, 1, 1, 1), std::invalid_argument);
}

TEST(FixedMapConfigurations, NestAlgorithmMapRobotsAndMinC) {
  const std::vector<ExperimentConfiguration> c =
      fixedMapConfigurations({"ec", "pg"}, {"a.txt", "b.map"}, {10, 50}, {1, 2, 10});
  ASSERT_EQ(c.size(), 2u * 2 * 2 * 3);
  EXPECT_EQ(c[0].algorithm, "ec");
  EXPECT_EQ(c[0].map_file, "a.txt");
  EXPECT_EQ(c[0].robots, 10);
  EXPECT_EQ(c[0].min_visits, 1);
  EXPECT_EQ(c[2].min_visits, 10);
  EXPECT_EQ(c[3].robots, 50);
  EXPECT_EQ(c[6].map_file, "b.map");
  EXPECT_EQ(c[12].algorithm, "pg");
  for (const ExperimentConfiguration& x : c) {
    EXPECT_EQ(x.set, "maps");
    EXPECT_EQ(x.size, 0);
    EXPECT_EQ(x.omega, -1);
  }
  EXPECT_THROW(fixedMapConfigurations({"dfs"}, {"a.txt"}, {1}, {1}), std::invalid_argument);
  EXPECT_THROW(fixedMapConfigurations({"nc"}, {""}, {1}, {1}), std::invalid_argument);
}

/// A 6x4 thesis grid cut by a wall in column 3: 12 free cells left of it (with cell 0), 8 right of it.
std::string mapWithAWall() {
  const std::string file = testing_support::testTmpPath("experiment_wall_6x4.txt");
  GridMap map(6, 4);
  for (int row = 0; row < 4; ++row) map.setBlocked(map.idOf(row, 3), true);
  saveMap(map, file);
  return file;
}

TEST(FixedMapOf, BlocksWhatTheFirstFreeCellCannotReach) {
  const GridMap map = fixedMapOf(mapWithAWall());
  const NavigationGraph g(map);
  EXPECT_EQ(g.vertexCount(), 12);
  EXPECT_FALSE(map.isBlocked(map.idOf(3, 2)));
  EXPECT_TRUE(map.isBlocked(map.idOf(0, 4)));
  EXPECT_THROW(fixedMapOf(testing_support::testTmpPath("experiment_missing.txt")), MapFormatError);
  const std::string blocked = testing_support::testTmpPath("experiment_all_blocked.txt");
  GridMap none(2, 2);
  for (VertexId id = 0; id < 4; ++id) none.setBlocked(id, true);
  saveMap(none, blocked);
  EXPECT_THROW(fixedMapOf(blocked), std::invalid_argument);
}

TEST(OnlineExperimentRunner, FixedMapSamplesShareTheMapAndDifferInTheSeed) {
  ExperimentOptions o = fewSamples();
  o.samples = 8;
  OnlineExperimentRunner runner(o);
  const std::vector<ExperimentConfiguration> configs =
      fixedMapConfigurations({"ec", "pg"}, {mapWithAWall(), "maps/city_20x20.txt"}, {3}, {2});
  for (const ExperimentConfiguration& c : configs) {
    SCOPED_TRACE(c.algorithm + " " + c.map_file);
    const ExperimentRow row = runner.run(c);
    const int cells = c.map_file == "maps/city_20x20.txt" ? 211 : 12;
    EXPECT_EQ(row.completed, 8);
    EXPECT_DOUBLE_EQ(row.free_cells.mean, cells);  // the reachable part only, the same in every sample
    EXPECT_DOUBLE_EQ(row.free_cells.stddev, 0.0);
    EXPECT_GE(row.max_length.mean, (2.0 * cells - 3) / 3.0);  // 2 |V| visits by 3 robots, the start once
    if (c.map_file == "maps/city_20x20.txt") {
      EXPECT_GT(row.max_length.stddev, 0.0);  // the simulation seed changes the walk
    }
    if (c.algorithm == "pg") {
      EXPECT_LT(row.mean_pg_residual, row.mean_pg_uniform_residual);
      EXPECT_DOUBLE_EQ(row.pg_certified, 1.0);
    }
  }
  // The city map's EC and PG* rows differ: the optimised P is used (PG* with the uniform P is EC).
  const ExperimentRow ec = runner.run(configs[1]);
  const ExperimentRow pg = runner.run(configs[3]);
  EXPECT_NE(ec.total_length.mean, pg.total_length.mean);
  const std::string line = experimentCsvLine(pg);
  EXPECT_NE(line.find(",city_20x20.txt,1"), std::string::npos) << line;
  EXPECT_NE(experimentJson(pg).find("\"map\":\"maps/city_20x20.txt\""), std::string::npos);
  ExperimentConfiguration missing = configs[0];
  missing.map_file = testing_support::testTmpPath("experiment_missing.txt");
  EXPECT_THROW(runner.run(missing), MapFormatError);
}

/// Entries of folder `dir` other than . and ..
int countEntries(const std::string& dir) {
  int n = 0;
  if (DIR* d = opendir(dir.c_str())) {
    while (const dirent* e = readdir(d))
      if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") ++n;
    closedir(d);
  }
  return n;
}

TEST(OnlineExperimentRunner, FixedMapsUseTheDiskCacheOfTheOfflinePhase) {
  ExperimentOptions o = fewSamples();
  o.samples = 2;
  o.offline_cache_dir = testing_support::freshTestDir("experiment_offline_cache");
  const ExperimentConfiguration pg = fixedMapConfigurations({"pg"}, {"maps/city_20x20.txt"}, {3}, {1})[0];
  OnlineExperimentRunner first(o);
  const ExperimentRow computed = first.run(pg);
  // The file the cache wrote is the one `coverage online --offline-cache` reads for this map and options.
  const NavigationGraph graph(fixedMapOf("maps/city_20x20.txt"));
  const CachedOfflinePhase cached = optimizeTransitionMatrixCached(graph, {}, o.offline, o.offline_cache_dir);
  EXPECT_TRUE(cached.from_cache);
  EXPECT_DOUBLE_EQ(cached.result.residual, computed.mean_pg_residual);
  OnlineExperimentRunner second(o);
  EXPECT_EQ(experimentJson(second.run(pg)), experimentJson(computed));
  // Generated maps never touch the disk cache.
  const int files_before = countEntries(o.offline_cache_dir);
  EXPECT_GE(files_before, 2);  // KEY.ptm and KEY.result
  second.run({"pg", "1", 6, 1, 3, 1});
  EXPECT_EQ(countEntries(o.offline_cache_dir), files_before);
}

TEST(ExperimentCsv, HeaderAndLineHaveTheSameColumns) {
  OnlineExperimentRunner runner(fewSamples());
  const std::string header = experimentCsvHeader();
  const std::string line = experimentCsvLine(runner.run({"ec", "4", 6, 1, 3, 1}));
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(line.begin(), line.end(), ','));
  EXPECT_EQ(line.substr(0, 17), "ec,4,6,1,3,1,6,1,");
}

}  // namespace
}  // namespace swarm_coverage
