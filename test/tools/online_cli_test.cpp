// `coverage online`, run as a process (interfaces.md: exit codes, result JSON, unreachable cells).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/online/online_lower_bound.h"
#include "swarm_coverage/online/transition_matrix.h"
#include "tools/cli_runner.h"

namespace swarm_coverage {
namespace {

using testing_support::CommandResult;

std::string tmpPath(const std::string& name) { return testing_support::testTmpPath("online_cli_" + name); }
std::string slurp(const std::string& path) { return testing_support::readText(path); }
bool exists(const std::string& path) { return testing_support::fileExists(path); }

std::string sourcePath(const std::string& relative) { return std::string(SWARM_COVERAGE_SOURCE_DIR) + "/" + relative; }

/// Runs `coverage online ARGS` (ARGS already shell-quoted where needed).
CommandResult online(const std::string& args) { return testing_support::runCoverage("online " + args, "online_cli"); }

// ---- a minimal reader for the fields the tests need ----

/// The integer after `"key":` (first occurrence at or after `from`); -1 if absent.
long long intField(const std::string& json, const std::string& key, std::size_t from = 0) {
  const std::size_t at = json.find("\"" + key + "\":", from);
  if (at == std::string::npos) return -1;
  return std::atoll(json.c_str() + at + key.size() + 3);
}

bool boolField(const std::string& json, const std::string& key) {
  return json.find("\"" + key + "\":true") != std::string::npos;
}

std::string stringField(const std::string& json, const std::string& key) {
  const std::string pattern = "\"" + key + "\":\"";
  const std::size_t at = json.find(pattern);
  if (at == std::string::npos) return "";
  const std::size_t begin = at + pattern.size();
  return json.substr(begin, json.find('"', begin) - begin);
}

/// Every "path":[...] array, in order.
std::vector<Path> paths(const std::string& json) {
  std::vector<Path> result;
  std::size_t at = 0;
  while ((at = json.find("\"path\":[", at)) != std::string::npos) {
    at += 8;
    const std::size_t end = json.find(']', at);
    Path p;
    std::stringstream items(json.substr(at, end - at));
    std::string item;
    while (std::getline(items, item, ',')) p.push_back(std::stoi(item));
    result.push_back(p);
    at = end;
  }
  return result;
}

/// Removes the wall-clock field so two runs can be compared.
std::string withoutRuntime(std::string json) {
  const std::size_t at = json.find("\"runtime_s\":");
  const std::size_t end = json.find(',', at);
  return json.erase(at, end - at);
}

TEST(OnlineCommand, RunsEveryAlgorithmToCompleteCoverageWithValidWalks) {
  const std::string map_path = sourcePath("maps/omega2_6x6.txt");
  const NavigationGraph graph(loadMap(map_path));
  for (const char* algorithm : {"nc", "lrta", "ec", "pg"}) {
    const std::string out = tmpPath(std::string(algorithm) + ".json");
    std::remove(out.c_str());
    const CommandResult run = online("--map '" + map_path + "' --robots 3 --algorithm " + algorithm +
                                     " --min-visits 2 --seed 7 --out '" + out + "'");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const std::string json = slurp(out);
    EXPECT_EQ(stringField(json, "algorithm"), algorithm);
    EXPECT_TRUE(boolField(json, "complete")) << json.substr(0, 300);
    EXPECT_EQ(intField(json, "free_cells"), graph.vertexCount());
    EXPECT_EQ(intField(json, "min_visits"), 2);
    const std::vector<Path> walks = paths(json);
    ASSERT_EQ(walks.size(), 3u);
    for (const Path& walk : walks) {
      EXPECT_EQ(describeWalkDefect(graph, walk), "");
      EXPECT_EQ(walk.front(), graph.vertices().front());  // the default start
    }
    EXPECT_TRUE(isCoverageComplete(graph, countVisits(graph, walks), 2));
    const PathMetrics metrics = computePathMetrics(walks);
    EXPECT_EQ(intField(json, "max_length"), metrics.max_length);
    EXPECT_EQ(intField(json, "total_length"), metrics.total_length);
    const std::vector<VertexId> starts(3, graph.vertices().front());
    EXPECT_EQ(intField(json, "lower_bound"), onlineLowerBound(graph, starts, 2));
    EXPECT_GE(metrics.max_length, intField(json, "lower_bound"));
    EXPECT_EQ(stringField(json, "lower_bound_kind"), kOnlineLowerBoundKind);
    if (std::string(algorithm) == "pg") {
      EXPECT_NE(json.find("\"kind\":\"optimised\""), std::string::npos);
    }
  }
}

TEST(OnlineCommand, PgRunsTheOfflinePhaseAbove400CellsAndCachesIt) {
  // 40x40 free grid, 1,600 cells: above the old limit, where pg used to fall back to the uniform P (= ec).
  const std::string map_path = sourcePath("maps/free_40x40.txt");
  const std::string cache = tmpPath("pg_cache"), out = tmpPath("pg_big.json"), ec_out = tmpPath("ec_big.json");
  std::system(("rm -rf '" + cache + "'").c_str());
  const std::string common = "--map '" + map_path + "' --robots 3 --min-visits 2 --seed 3 ";
  const CommandResult first = online(common + "--algorithm pg --offline-cache '" + cache + "' --out '" + out + "'");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  std::string json = slurp(out);
  EXPECT_EQ(stringField(json, "kind"), "optimised");
  EXPECT_EQ(stringField(json, "method"), "flow-program");
  EXPECT_TRUE(boolField(json, "certified")) << json.substr(json.find("transition_matrix"));
  EXPECT_EQ(stringField(json, "cache"), "miss");
  EXPECT_NE(json.find("\"seconds\":"), std::string::npos);
  EXPECT_NE(json.find("\"lower_bound\":"), std::string::npos);
  const long long pg_max = intField(json, "max_length");
  const CommandResult second = online(common + "--algorithm pg --offline-cache '" + cache + "' --out '" + out + "'");
  ASSERT_EQ(second.exit_code, 0) << second.err;
  json = slurp(out);
  EXPECT_EQ(stringField(json, "cache"), "hit");
  EXPECT_EQ(intField(json, "max_length"), pg_max);  // the same P from the cache
  const CommandResult ec = online(common + "--algorithm ec --out '" + ec_out + "'");
  ASSERT_EQ(ec.exit_code, 0) << ec.err;
  EXPECT_NE(intField(slurp(ec_out), "max_length"), pg_max);
  const CommandResult off = online(common + "--algorithm pg --no-offline-cache --out '" + out + "'");
  ASSERT_EQ(off.exit_code, 0) << off.err;
  EXPECT_EQ(stringField(slurp(out), "cache"), "off");
  EXPECT_NE(online(common + "--algorithm ec --no-offline-cache --out '" + out + "'").exit_code, 0);
}

TEST(OnlineCommand, StartsFaultsAndReproducibility) {
  const std::string map_path = sourcePath("maps/omega3_8x8.txt");
  const NavigationGraph graph(loadMap(map_path));
  const VertexId a = graph.vertices()[0], b = graph.vertices()[graph.vertexCount() - 1];
  const std::string out1 = tmpPath("r1.json"), out2 = tmpPath("r2.json"), out3 = tmpPath("r3.json");
  const std::string args = "--map '" + map_path + "' --robots 2 --algorithm nc --starts " + std::to_string(a) + "," +
                           std::to_string(b) + " --async --loss 0.3 --delay 1.5 --jitter 0.2 --fail 1:5";
  ASSERT_EQ(online(args + " --seed 3 --out '" + out1 + "'").exit_code, 0);
  ASSERT_EQ(online(args + " --seed 3 --out '" + out2 + "'").exit_code, 0);
  ASSERT_EQ(online(args + " --seed 4 --out '" + out3 + "'").exit_code, 0);
  const std::string j1 = slurp(out1), j3 = slurp(out3);
  EXPECT_EQ(withoutRuntime(j1), withoutRuntime(slurp(out2)));
  EXPECT_NE(paths(j1), paths(j3));
  EXPECT_TRUE(boolField(j1, "complete"));
  const std::vector<Path> walks = paths(j1);
  ASSERT_EQ(walks.size(), 2u);
  EXPECT_EQ(walks[0].front(), a);
  EXPECT_EQ(walks[1].front(), b);
  EXPECT_LE(pathLength(walks[1]), 5);  // robot 1 failed at t = 5
  EXPECT_GT(intField(j1, "lost"), 0);
  EXPECT_NE(j1.find("\"mode\":\"asynchronous\""), std::string::npos);
}

// The command's own sections (simulation, transition_matrix, failures) go through addExtraJson: they close the
// report, in this order and in this layout, as before (issue 10; checked byte for byte against the hand-built
// version when it changed).
TEST(OnlineCommand, ItsOwnSectionsCloseTheReportInTheirLayout) {
  const std::string out = tmpPath("sections.json");
  ASSERT_EQ(online("--map '" + sourcePath("maps/omega2_6x6.txt") +
                   "' --robots 2 --algorithm pg --uniform-p --seed 5 --fail 0:3 --fail 1:7 --out '" + out + "'")
                .exit_code,
            0);
  const std::string json = slurp(out);
  const std::size_t simulation = json.find(",\"simulation\":{\"mode\":\"synchronous\",\"seed\":5,\"steps\":");
  ASSERT_NE(simulation, std::string::npos) << json;
  const long long steps = intField(json, "steps", simulation);
  const std::string tail = ",\"max_steps\":10000000,\"messages_sent\":" + std::to_string(intField(json, "messages_sent")) +
                           ",\"deliveries\":" + std::to_string(intField(json, "deliveries")) +
                           ",\"lost\":0,\"duplicates_ignored\":0},\"transition_matrix\":{\"kind\":\"uniform\"},"
                           "\"failures\":[{\"robot\":0,\"at\":3.0},{\"robot\":1,\"at\":7.0}]}\n";
  const std::string steps_and_time = "\"steps\":" + std::to_string(steps) + ",\"time\":" + std::to_string(steps) + ".0";
  EXPECT_NE(json.find(steps_and_time, simulation), std::string::npos) << json;
  ASSERT_GE(json.size(), tail.size());
  EXPECT_EQ(json.substr(json.size() - tail.size()), tail);
  EXPECT_LT(json.find("\"runtime_s\":"), simulation);  // after every common section
}

TEST(OnlineCommand, UnreachableCellsNeedTheFlag) {
  const std::string map_path = tmpPath("courtyard.txt");
  {
    std::ofstream m(map_path);
    m << "0 0 0 0 0\n0 1 1 1 0\n0 1 0 1 0\n0 1 1 1 0\n0 0 0 0 0\n";  // cell 12 is a closed courtyard
  }
  const std::string out = tmpPath("courtyard.json");
  std::remove(out.c_str());
  const CommandResult refused = online("--map '" + map_path + "' --robots 2 --algorithm lrta --out '" + out + "'");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("1 of 17 free cells are unreachable"), std::string::npos) << refused.err;
  EXPECT_FALSE(exists(out));
  const CommandResult run =
      online("--map '" + map_path + "' --robots 2 --algorithm lrta --allow-unreachable --out '" + out + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string json = slurp(out);
  EXPECT_EQ(intField(json, "unreachable_cells"), 1);
  EXPECT_EQ(intField(json, "free_cells"), 17);  // the map's free cells; 16 of them reachable
  EXPECT_TRUE(boolField(json, "complete"));
}

TEST(OnlineCommand, UsesAGivenTransitionMatrix) {
  const std::string map_path = sourcePath("maps/omega1_6x6.txt");
  const NavigationGraph graph(loadMap(map_path));
  const std::string matrix = tmpPath("p.ptm"), out = tmpPath("pg_file.json");
  saveTransitionMatrix(TransitionMatrix::uniform(graph), graph, matrix);
  // The optimised P written by one run is read back by another.
  const std::string saved = tmpPath("saved.ptm");
  std::remove(saved.c_str());
  const CommandResult optimise = online("--map '" + map_path + "' --robots 2 --algorithm pg --epsilon 0.05 " +
                                        "--save-transition-matrix '" + saved + "' --out '" + out + "'");
  ASSERT_EQ(optimise.exit_code, 0) << optimise.err;
  const TransitionMatrix p = loadTransitionMatrix(graph, saved);
  EXPECT_NEAR(p.minEdgeProbability(), 0.05, 1e-9);  // lambda* is unattainable here: some edges sit on the floor
  EXPECT_NE(p.probabilities(), TransitionMatrix::uniform(graph).probabilities());
  const CommandResult run = online("--map '" + map_path + "' --robots 2 --algorithm pg --transition-matrix '" + matrix +
                                   "' --out '" + out + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(slurp(out).find("\"kind\":\"file\""), std::string::npos);
  const CommandResult other =
      online("--map '" + sourcePath("maps/omega1_8x8.txt") + "' --robots 2 --algorithm pg --transition-matrix '" +
             matrix + "' --out '" + tmpPath("never.json") + "'");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("error: "), std::string::npos);
}

TEST(OnlineCommand, BadInputExitsTwoAndWritesNothing) {
  const std::string map = "--map '" + sourcePath("maps/omega2_6x6.txt") + "'";
  const std::string out = tmpPath("never.json");
  std::remove(out.c_str());
  const std::string o = " --out '" + out + "'";
  const std::vector<std::string> bad = {
      "--robots 2 --algorithm nc" + o,                                // no map
      map + " --algorithm nc" + o,                                    // no robots
      map + " --robots 2" + o,                                        // no algorithm
      map + " --robots 2 --algorithm nc",                             // no output
      map + " --robots 2 --algorithm astar" + o,                      // unknown algorithm
      map + " --robots 0 --algorithm nc" + o,                         // no robot
      map + " --robots two --algorithm nc" + o,                       // not a number
      map + " --robots 2 --algorithm nc --starts 0,1,2" + o,          // three starts for two robots
      map + " --robots 2 --algorithm nc --start 3" + o,               // start on an obstacle
      map + " --robots 2 --algorithm nc --start 36" + o,              // start outside the grid
      map + " --robots 2 --algorithm nc --start 0 --starts 0,1" + o,  // both
      map + " --robots 2 --algorithm nc --min-visits 0" + o,          // c < 1
      map + " --robots 2 --algorithm nc --loss 1.5" + o,              // not a probability
      map + " --robots 2 --algorithm nc --delay 1" + o,               // needs --async
      map + " --robots 2 --algorithm nc --fail 2:3" + o,              // robot 2 of 2 does not exist
      map + " --robots 2 --algorithm nc --fail 1" + o,                // not ROBOT:AT
      map + " --robots 2 --algorithm nc --epsilon 0.1" + o,           // pg only
      map + " --robots 2 --algorithm nc --frobnicate" + o,            // unknown option
      "--map '" + sourcePath("maps/no_such_map.txt") + "' --robots 2 --algorithm nc" + o,  // missing file
  };
  for (const std::string& args : bad) {
    const CommandResult run = online(args);
    EXPECT_EQ(run.exit_code, 2) << args << "\n" << run.err;
    EXPECT_EQ(run.err.rfind("error: ", 0), 0u) << args << "\n" << run.err;
    EXPECT_FALSE(exists(out)) << args;
  }
}

TEST(OnlineCommand, HelpExitsZero) {
  const CommandResult run = online("--help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("--algorithm nc|lrta|ec|pg"), std::string::npos);
}

}  // namespace
}  // namespace swarm_coverage
