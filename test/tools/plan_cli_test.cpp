// Tests of `coverage plan` through the built executable (interfaces.md: result JSON, exit codes).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "tools/cli_runner.h"

namespace swarm_coverage {
namespace {

std::string planTmpDir() { return swarm_coverage::testing_support::testDir("plan_cli"); }

std::string writePlanMap(const std::string& name, const std::vector<std::string>& rows) {
  const std::string path = planTmpDir() + "/" + name;
  std::ofstream out(path);
  for (const std::string& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) out << (c ? " " : "") << (row[c] == '#' ? '1' : '0');
    out << "\n";
  }
  return path;
}

struct PlanRun {
  int exit_code = -1;
  std::string err;
};

PlanRun runCoverage(const std::string& subcommand, const std::string& arguments, std::string* out_text = nullptr) {
  const testing_support::CommandResult result = testing_support::runCoverage(subcommand + " " + arguments, "plan_cli");
  if (out_text != nullptr) *out_text = result.out;
  return PlanRun{result.exit_code, result.err};
}

PlanRun runPlan(const std::string& arguments) { return runCoverage("plan", arguments); }

std::string readPlanFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The "path" arrays of the result JSON, in order (a minimal reader for our own compact output).
std::vector<Path> pathsOf(const std::string& json) {
  std::vector<Path> paths;
  std::size_t at = 0;
  while ((at = json.find("\"path\":[", at)) != std::string::npos) {
    at += 8;
    const std::size_t end = json.find(']', at);
    Path path;
    std::stringstream items(json.substr(at, end - at));
    std::string item;
    while (std::getline(items, item, ',')) path.push_back(std::stoi(item));
    paths.push_back(path);
    at = end;
  }
  return paths;
}

/// The number after "key": in the JSON text (first occurrence).
double numberOf(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return -1.0;
  return std::stod(json.substr(at + key.size() + 3));
}

TEST(PlanCli, WritesClosedCoveringWalksWithBoundAndGap) {
  const std::vector<std::string> rows = {"....", "..##", "..##", "...."};
  const std::string map = writePlanMap("readme.txt", rows);
  const std::string out = planTmpDir() + "/readme_plan.json";
  std::remove(out.c_str());
  const PlanRun run = runPlan("--map '" + map + "' --robots 2 --starts 0,12 --time-limit 0.2 --out '" + out + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string json = readPlanFile(out);
  GridMap grid(4, 4);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) grid.setBlocked(r, c, rows[r][c] == '#');
  }
  const NavigationGraph graph(grid);
  const std::vector<Path> paths = pathsOf(json);
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(paths[0].front(), 0);
  EXPECT_EQ(paths[0].back(), 0);
  EXPECT_EQ(paths[1].front(), 12);
  EXPECT_EQ(paths[1].back(), 12);
  for (const Path& p : paths) EXPECT_EQ(describeWalkDefect(graph, p), "");
  EXPECT_TRUE(isCoverageComplete(graph, countVisits(graph, paths), 1));
  const double max_length = numberOf(json, "max_length");
  EXPECT_EQ(max_length, std::max(pathLength(paths[0]), pathLength(paths[1])));
  // 12 free cells, 2 distinct starts, 2 robots: counting bound ceil(10 / 2) + 1 = 6; distance bound
  // 2 * max_v min_i d = 2 * 3 (cell (0,3) is 3 from start 0) = 6; the dead ends (0,2)-(0,3) and (3,2)-(3,3) have 4
  // pendant bridges, so the dead-end bound is ceil((10 + 4) / 2) + 1 = 8 (the optimum: each robot walks round its
  // 2x2 block and into its dead end and back).
  EXPECT_EQ(numberOf(json, "lower_bound"), 8.0);
  EXPECT_NEAR(numberOf(json, "gap"), max_length / 8.0, 1e-9);
  EXPECT_NE(json.find("\"lower_bound_parts\":{\"counting\":6,\"dead_end\":8,\"pendant_bridges\":4,"), std::string::npos)
      << json;
  EXPECT_NE(json.find("\"algorithm\":\"improved\""), std::string::npos);
  EXPECT_NE(json.find("\"complete\":true"), std::string::npos);
  EXPECT_NE(json.find("\"free_cells\":12"), std::string::npos);
}

TEST(PlanCli, EveryAlgorithmByNameAndTheDefaultStart) {
  const std::string map = writePlanMap("small.txt", {"....", ".#..", "...."});
  for (const std::string name : {"greedy-nn", "greedy-astar", "greedy-fw", "greedy-fw-fast", "improved", "partition"}) {
    const std::string out = planTmpDir() + "/small_" + name + ".json";
    const PlanRun run =
        runPlan("--map '" + map + "' --robots 3 --algorithm " + name + " --time-limit 0.1 --out '" + out + "'");
    ASSERT_EQ(run.exit_code, 0) << name << ": " << run.err;
    const std::string json = readPlanFile(out);
    EXPECT_NE(json.find("\"algorithm\":\"" + name + "\""), std::string::npos);
    const std::vector<Path> paths = pathsOf(json);
    ASSERT_EQ(paths.size(), 3u);
    for (const Path& p : paths) EXPECT_EQ(p.front(), 0) << "default start is the first free cell";
  }
}

TEST(PlanCli, SpreadStartsByFarthestPointSampling) {
  const std::string map = writePlanMap("corridor.txt", {"#....."});
  const std::string out = planTmpDir() + "/corridor_plan.json";
  const PlanRun run = runPlan("--map '" + map + "' --robots 3 --spread-starts --out '" + out + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<Path> paths = pathsOf(readPlanFile(out));
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_EQ(paths[0].front(), 1);
  EXPECT_EQ(paths[1].front(), 5);
  EXPECT_EQ(paths[2].front(), 3);
}

TEST(PlanCli, UnreachableCellsNeedTheFlag) {
  const std::string map = writePlanMap("split.txt", {"..#."});
  const std::string out = planTmpDir() + "/split_plan.json";
  std::remove(out.c_str());
  PlanRun run = runPlan("--map '" + map + "' --robots 1 --out '" + out + "'");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("1 of 3 free cells are unreachable"), std::string::npos) << run.err;
  EXPECT_FALSE(std::ifstream(out).good());
  run = runPlan("--map '" + map + "' --robots 1 --allow-unreachable --out '" + out + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string json = readPlanFile(out);
  EXPECT_NE(json.find("\"unreachable_cells\":1"), std::string::npos);
  EXPECT_NE(json.find("\"free_cells\":3"), std::string::npos);  // the map's free cells, the unreachable one too
  EXPECT_NE(json.find("\"complete\":true"), std::string::npos);
  EXPECT_EQ(pathsOf(json), std::vector<Path>({{0, 1, 0}}));
}

TEST(PlanCli, MaxStepsGivesTheSameWalksWhateverTheTimeLimit) {
  // Rooms behind doors: the planner does not meet its bound at once, so its steps matter.
  const std::string map = writePlanMap(
      "steps.txt", {"......#.......", "......#.......", "..............", "......#.......", "###.####.##.##",
                    "......#.......", "......#.......", "..............", "......#......."});
  for (const std::string name : {"improved", "partition"}) {
    std::vector<std::vector<Path>> walks;
    for (const char* time_limit : {"60", "600"}) {
      const std::string out = planTmpDir() + "/steps_" + name + "_" + time_limit + ".json";
      const PlanRun run = runPlan("--map '" + map + "' --robots 3 --spread-starts --algorithm " + name +
                                  " --max-steps 4 --seed 3 --time-limit " + time_limit + " --out '" + out + "'");
      ASSERT_EQ(run.exit_code, 0) << name << ": " << run.err;
      const std::string json = readPlanFile(out);
      EXPECT_EQ(numberOf(json, "max_steps"), 4.0) << json;
      walks.push_back(pathsOf(json));
      ASSERT_EQ(walks.back().size(), 3u) << name;
    }
    EXPECT_EQ(walks[0], walks[1]) << name << ": the same --seed and --max-steps give the same walks";
  }
  const std::string out = planTmpDir() + "/steps_none.json";
  ASSERT_EQ(runPlan("--map '" + map + "' --robots 2 --time-limit 0.1 --out '" + out + "'").exit_code, 0);
  EXPECT_EQ(numberOf(readPlanFile(out), "max_steps"), -1.0) << "no cap without --max-steps";
}

TEST(PlanCli, BadInputExitsTwoAndWritesNothing) {
  const std::string map = writePlanMap("bad.txt", {"..", "#."});
  const std::string out = planTmpDir() + "/bad_plan.json";
  std::remove(out.c_str());
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--map '" + map + "' --robots 2 --starts 0,1,3 --out '" + out + "'", "3 starts for 2 robots"},
      {"--map '" + map + "' --robots 1 --start 2 --out '" + out + "'", "2"},
      {"--map '" + map + "' --robots 1 --algorithm fastest --out '" + out + "'", "unknown --algorithm"},
      {"--map '" + map + "' --robots 0 --out '" + out + "'", "--robots"},
      {"--map '" + map + "' --robots 1", "--out is required"},
      {"--map '" + planTmpDir() + "/missing.txt' --robots 1 --out '" + out + "'", "missing.txt"},
      {"--map '" + map + "' --robots 1 --start 0 --starts 0 --out '" + out + "'", "not both"},
      {"--map '" + map + "' --robots 1 --time-limit -1 --out '" + out + "'", "--time-limit"},
      {"--map '" + map + "' --robots 1 --max-steps -1 --out '" + out + "'", "--max-steps '-1'"},
      {"--map '" + map + "' --robots 1 --max-steps many --out '" + out + "'", "--max-steps 'many'"},
  };
  for (const auto& c : cases) {
    const PlanRun run = runPlan(c.first);
    EXPECT_EQ(run.exit_code, 2) << c.first;
    EXPECT_NE(run.err.find(c.second), std::string::npos) << c.first << "\n" << run.err;
    EXPECT_NE(run.err.find("error"), std::string::npos);
  }
  EXPECT_FALSE(std::ifstream(out).good());
  EXPECT_EQ(runPlan("--help").exit_code, 0);
}

TEST(RobotsCli, SweepsRobotCountsAndPrintsTheBest) {
  const std::string map = writePlanMap("free5.txt", {".....", ".....", ".....", ".....", "....."});
  std::string out;
  const PlanRun run = runCoverage("robots", "--map '" + map + "' --max-robots 4 --algorithm greedy-fw-fast", &out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::stringstream lines(out);
  std::string line;
  int rows = 0;
  int best = 0;
  while (std::getline(lines, line)) {
    if (!line.empty() && line[0] >= '1' && line[0] <= '9') ++rows;
    if (line.compare(0, 8, "R_best: ") == 0) best = std::stoi(line.substr(8));
  }
  EXPECT_EQ(rows, 4);
  EXPECT_GE(best, 1);
  EXPECT_LE(best, 4);
  EXPECT_NE(out.find("weights: 1 0.5 0.1"), std::string::npos) << out;
  // With lambda_1 only, R_best has the shortest longest tour of the sweep.
  EXPECT_EQ(runCoverage("robots", "--map '" + map + "' --max-robots 2 --weights 1,0,0", &out).exit_code, 0);
  EXPECT_NE(out.find("R_best: 2"), std::string::npos) << out;
  const PlanRun bad = runCoverage("robots", "--map '" + map + "' --max-robots 2 --weights 1,x,0");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--weights"), std::string::npos);
  EXPECT_EQ(runCoverage("robots", "--map '" + map + "'").exit_code, 2);
}

TEST(RobotsCli, BadInputExitsTwoNamingTheOption) {
  const std::string map = writePlanMap("robots_bad.txt", {"..", "#."});
  const std::string m = "--map '" + map + "' ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--max-robots 2", "--map is required"},
      {m, "--max-robots is required"},
      {m + "--max-robots", "option --max-robots needs a value"},
      {m + "--max-robots 0", "--max-robots '0'"},
      {m + "--max-robots two", "--max-robots 'two'"},
      {m + "--max-robots 2 --start x", "--start 'x'"},
      {m + "--max-robots 2 --start 2", "start vertex 2 (row 1, col 0) is on an obstacle"},
      {m + "--max-robots 2 --start 9", "start vertex 9 is outside"},
      {m + "--max-robots 2 --algorithm fastest", "unknown --algorithm 'fastest'"},
      {m + "--max-robots 2 --time-limit -1", "--time-limit '-1'"},
      {m + "--max-robots 2 --time-limit soon", "--time-limit 'soon'"},
      {m + "--max-robots 2 --seed -1", "--seed '-1'"},
      {m + "--max-robots 2 --weights 1,2", "--weights needs three"},
      {m + "--max-robots 2 --weights 1,0,-1", "--weights '-1'"},
      {m + "--max-robots 2 --starts 0", "unknown option '--starts'"},
      {m + "--max-robots 2 --spread-starts", "unknown option '--spread-starts'"},
      {m + "--max-robots 2 --start 0 --start 1", "--start given more than once"},
      {m + "--max-robots 2 extra", "unexpected argument 'extra'"},
      {"--map '" + planTmpDir() + "/missing.txt' --max-robots 2", "missing.txt"},
  };
  for (const auto& c : cases) {
    std::string out;
    const PlanRun run = runCoverage("robots", c.first, &out);
    EXPECT_EQ(run.exit_code, 2) << c.first;
    EXPECT_EQ(run.err.rfind("error: ", 0), 0u) << c.first << "\n" << run.err;
    EXPECT_NE(run.err.find(c.second), std::string::npos) << c.first << "\n" << run.err;
    EXPECT_EQ(out, "") << c.first;
  }
}

TEST(RobotsCli, UnreachableCellsNeedTheFlag) {
  const std::string map = writePlanMap("robots_split.txt", {"..#."});
  std::string out;
  PlanRun run = runCoverage("robots", "--map '" + map + "' --max-robots 2", &out);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("1 of 3 free cells are unreachable from the start (pass --allow-unreachable"),
            std::string::npos)
      << run.err;
  run = runCoverage("robots", "--map '" + map + "' --max-robots 2 --allow-unreachable --seed 7", &out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // Cells 0 and 1 only: one robot walks 0-1-0 (length 2), and a second robot cannot shorten that.
  EXPECT_NE(out.find("\n1 2 2 0 2 "), std::string::npos) << out;
  EXPECT_NE(out.find("algorithm: improved, start 0"), std::string::npos) << out;
}

TEST(PlanningCli, HelpListsEveryOption) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> commands = {
      {"plan",
       {"--map", "--robots", "--start ", "--starts", "--spread-starts", "--algorithm", "--time-limit", "--seed",
        "--allow-unreachable", "--max-steps", "--out"}},
      {"robots",
       {"--map", "--max-robots", "--start ", "--algorithm", "--time-limit", "--seed", "--weights",
        "--allow-unreachable"}},
  };
  for (const auto& command : commands) {
    std::string out;
    const PlanRun run = runCoverage(command.first, "--help", &out);
    EXPECT_EQ(run.exit_code, 0) << command.first;
    for (const std::string& option : command.second) {
      // Each option is described on a line of its own, "  --name ...".
      EXPECT_NE(out.find("\n  " + option), std::string::npos) << command.first << " " << option << "\n" << out;
    }
    for (const char* name : {"greedy-nn", "greedy-fw", "improved", "partition"}) {
      EXPECT_NE(out.find(name), std::string::npos) << command.first << " lists algorithm " << name;
    }
  }
}

}  // namespace
}  // namespace swarm_coverage
