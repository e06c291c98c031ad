// `coverage experiments-online`, run as a process on a few samples (files written, exit codes).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/test_folders.h"

namespace swarm_coverage {
namespace {

struct CommandResult {
  int exit_code;
  std::string err;
};

std::string tmpDir(const std::string& name) {
  return swarm_coverage::testing_support::testDir("experiments_online_" + name);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string f;
  while (std::getline(in, f, ',')) out.push_back(f);
  return out;
}

CommandResult run(const std::string& args) {
  const std::string err = swarm_coverage::testing_support::testTmpPath("experiments_online_stderr");
  const std::string command =
      std::string("'") + COVERAGE_EXECUTABLE + "' experiments-online " + args + " >/dev/null 2>'" + err + "'";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(err)};
}

TEST(ExperimentsOnlineCommand, WritesConsistentRowsAndShowsProgress) {
  const std::string dir = tmpDir("small");
  for (const char* f : {"online_experiments.csv", "online_experiments.json", "count_maps.csv", "robot_sweep_loss.csv"})
    std::remove((dir + "/" + f).c_str());
  const CommandResult r =
      run("--out-dir '" + dir + "' --samples 3 --seed 5 --sets 1,single --algorithms nc,pg --heatmap-steps 10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("configuration 14 of 14"), std::string::npos) << r.err;
  const std::vector<std::string> csv = lines(slurp(dir + "/online_experiments.csv"));
  ASSERT_EQ(csv.size(), 1u + 2 * (3 + 4));
  const std::vector<std::string> header = fields(csv[0]);
  ASSERT_EQ(header[0], "algorithm");
  ASSERT_EQ(header[7], "completion_rate");
  ASSERT_EQ(header[8], "max_mean");
  ASSERT_EQ(header[10], "total_mean");
  for (std::size_t i = 1; i < csv.size(); ++i) {
    const std::vector<std::string> f = fields(csv[i]);
    ASSERT_EQ(f.size(), header.size()) << csv[i];
    EXPECT_EQ(f[6], "3");                                    // samples
    EXPECT_EQ(std::stod(f[7]), 1.0) << csv[i];               // completion rate
    EXPECT_LE(std::stod(f[8]), std::stod(f[10])) << csv[i];  // mean max <= mean total
    for (int ci : {9, 11, 13}) EXPECT_GE(std::stod(f[ci]), 0.0) << csv[i];
  }
  EXPECT_NE(slurp(dir + "/online_experiments.json").find("\"rows\":[{\"algorithm\":\"nc\""), std::string::npos);
  // 5 variants x 25 cells of the 5x5 grid, one step count.
  EXPECT_EQ(lines(slurp(dir + "/count_maps.csv")).size(), 1u + 5 * 25);
  std::ifstream sweep(dir + "/robot_sweep_loss.csv");
  EXPECT_FALSE(sweep.good());  // no sweep requested

  // Same seed, same CSV.
  const std::string first = slurp(dir + "/online_experiments.csv");
  ASSERT_EQ(run("--out-dir '" + dir +
                "' --samples 3 --seed 5 --sets 1,single --algorithms nc,pg "
                "--heatmap-steps none --quiet")
                .exit_code,
            0);
  EXPECT_EQ(slurp(dir + "/online_experiments.csv"), first);
}

TEST(ExperimentsOnlineCommand, SweepWritesTheLossAndOneRBestPerGrid) {
  const std::string dir = tmpDir("sweep");
  const CommandResult r =
      run("--out-dir '" + dir + "' --samples 2 --sets sweep --algorithms nc --heatmap-steps none --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const std::vector<std::string> loss = lines(slurp(dir + "/robot_sweep_loss.csv"));
  ASSERT_EQ(loss.size(), 1u + 30);
  const std::vector<std::string> header = fields(loss[0]);
  ASSERT_EQ(header.back(), "r_best");
  for (std::size_t i = 1; i < loss.size(); ++i) {
    const std::vector<std::string> f = fields(loss[i]);
    const int best = std::stoi(f.back());
    EXPECT_GE(best, 1);
    EXPECT_LE(best, 10);
    EXPECT_EQ(f.back(), fields(loss[1 + 10 * ((i - 1) / 10)]).back());  // one R_best per grid
  }
}

bool exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

// Set "maps" (issue 16): one row per algorithm, map file, robot count and min c, the map named in the CSV.
TEST(ExperimentsOnlineCommand, MapsSetRunsTheGivenMapFiles) {
  const std::string dir = tmpDir("maps");
  std::remove((dir + "/online_experiments.csv").c_str());
  const CommandResult r = run("--out-dir '" + dir +
                              "' --samples 3 --sets maps --maps maps/city_20x20.txt,maps/omega3_8x8.txt "
                              "--map-robots 2,5 --map-min-visits 1,2 --algorithms ec,pg --heatmap-steps none");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("configuration 16 of 16: pg set maps maps/omega3_8x8.txt robots 5 min c 2"), std::string::npos)
      << r.err;
  const std::vector<std::string> csv = lines(slurp(dir + "/online_experiments.csv"));
  ASSERT_EQ(csv.size(), 1u + 2 * 2 * 2 * 2);
  const std::vector<std::string> header = fields(csv[0]);
  ASSERT_EQ(header[header.size() - 2], "map");
  ASSERT_EQ(header[header.size() - 1], "pg_certified");
  for (std::size_t i = 1; i < csv.size(); ++i) {
    const std::vector<std::string> f = fields(csv[i]);
    ASSERT_EQ(f.size(), header.size()) << csv[i];
    EXPECT_EQ(f[1], "maps");
    EXPECT_EQ(f[f.size() - 2], i <= 4 || (i >= 9 && i <= 12) ? "city_20x20.txt" : "omega3_8x8.txt") << csv[i];
    EXPECT_EQ(std::stod(f[7]), 1.0) << csv[i];  // completion rate
    EXPECT_EQ(std::stod(f[f.size() - 1]), f[0] == "pg" ? 1.0 : 0.0) << csv[i];  // certified P for pg
  }
  EXPECT_NE(slurp(dir + "/online_experiments.json").find("\"maps\":[\"maps/city_20x20.txt\",\"maps/omega3_8x8.txt\"]"),
            std::string::npos);
  // plot_online.py turns it into the fixed-map section of the report (beside a small chapter-5 run).
  const std::string chapter5 = tmpDir("maps_chapter5"), md = dir + "/report.md";
  ASSERT_EQ(run("--out-dir '" + chapter5 + "' --samples 2 --sets 1 --algorithms ec --heatmap-steps none --quiet")
                .exit_code,
            0);
  std::remove(md.c_str());
  const std::string plot = "/usr/bin/python3 '" + std::string(SWARM_COVERAGE_SOURCE_DIR) +
                           "/scripts/plot_online.py' --data '" + chapter5 + "' --img '" + dir + "/img' --md '" + md +
                           "' --data-maps '" + dir + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(plot.c_str()), 0);
  const std::string report = slurp(md);
  EXPECT_NE(report.find("## PatrolGRAPH\\* against EC, NC and LRTA\\* on fixed maps"), std::string::npos) << report;
  EXPECT_NE(report.find("| city_20x20.txt | 211 | 3 | "), std::string::npos) << report;  // cells, samples, residual
  EXPECT_NE(report.find("| omega3_8x8.txt | 5 | 2 | "), std::string::npos) << report;  // robots, min c
  EXPECT_EQ(report.find("| Node Counting |"), std::string::npos);  // only EC and PG* ran
  EXPECT_NE(report.find("**Does PG\\* beat EC once its P is really optimised?** Over the 8 "), std::string::npos);
  EXPECT_TRUE(exists(dir + "/img/maps.png"));
}

// scripts/plot_online.py turns a small run into the PNGs and the report beside the thesis's tables.
TEST(PlotOnlineScript, WritesThePlotsAndTheReportFromASmallRun) {
  const std::string dir = tmpDir("plot");
  const CommandResult r = run("--out-dir '" + dir + "' --samples 2 --sets 1,single,single_lrta_values,sweep " +
                              "--algorithms nc,lrta --heatmap-steps 10 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = dir + "/report.md", img = dir + "/img";
  std::remove(md.c_str());
  const std::string command = "/usr/bin/python3 '" + std::string(SWARM_COVERAGE_SOURCE_DIR) +
                              "/scripts/plot_online.py' --data '" + dir + "' --img '" + img + "' --md '" + md +
                              "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0);
  const std::string report = slurp(md);
  EXPECT_NE(report.find("## Table 5.1"), std::string::npos);
  EXPECT_NE(report.find("## Table 5.2: Node Counting"), std::string::npos);
  // Thesis Table 5.1, NC min c = 10: 178, beside our value.
  EXPECT_NE(report.find("| Node Counting | 10 | 178 | "), std::string::npos);
  EXPECT_NE(report.find("| thesis, Node Counting | 6 | 7 | 10 |"), std::string::npos);
  for (const char* png : {"sweep_5x5.png", "sweep_10x10.png", "sweep_15x15.png", "count_maps.png"})
    EXPECT_TRUE(exists(img + "/" + png)) << png;
}

TEST(ExperimentsOnlineCommand, BadArgumentsExitTwo) {
  const std::string dir = tmpDir("bad");
  for (const std::string& args : {std::string("--samples 10"), "--out-dir '" + dir + "' --samples 1",
                                  "--out-dir '" + dir + "' --sets 5", "--out-dir '" + dir + "' --algorithms nc,dfs",
                                  "--out-dir '" + dir + "' --lambda 1,2", "--out-dir '" + dir + "' --heatmap-steps 0",
                                  "--out-dir '" + dir + "' --async-jitter 1", "--out-dir '" + dir + "' extra",
                                  "--out-dir '" + dir + "' --unknown", std::string("--out-dir /nonexistent/dir"),
                                  "--out-dir '" + dir + "' --sets maps", "--out-dir '" + dir + "' --map-robots 10",
                                  "--out-dir '" + dir + "' --offline-cache '" + dir + "'",
                                  "--out-dir '" + dir + "' --sets 1 --maps maps/city_20x20.txt",
                                  "--out-dir '" + dir + "' --maps maps/city_20x20.txt --map-robots 0",
                                  "--out-dir '" + dir + "' --maps maps/city_20x20.txt --map-min-visits x"}) {
    const CommandResult r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find("error"), std::string::npos) << args << ": " << r.err;
  }
  // A map file that cannot be read is named, before any configuration runs.
  const CommandResult missing = run("--out-dir '" + dir + "' --maps maps/city_20x20.txt,maps/no_such_map.txt");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("maps/no_such_map.txt"), std::string::npos) << missing.err;
  EXPECT_EQ(missing.err.find("configuration 1 of"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace swarm_coverage
