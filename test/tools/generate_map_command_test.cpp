// The `coverage generate-map` subcommand, run as a process (interfaces.md: exit codes, messages).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/random_map.h"
#include "tools/cli_runner.h"

namespace swarm_coverage {
namespace {

using testing_support::CommandResult;

std::string tmpPath(const std::string& name) { return testing_support::testTmpPath("generate_map_" + name); }
bool exists(const std::string& path) { return testing_support::fileExists(path); }

/// Runs `coverage generate-map ARGS` (ARGS already shell-quoted where needed).
CommandResult generateMap(const std::string& args) {
  return testing_support::runCoverage("generate-map " + args, "generate_map");
}

TEST(GenerateMapCommand, WritesTheGeneratorsMap) {
  const std::string path = tmpPath("omega2.txt");
  std::remove(path.c_str());
  const CommandResult run = generateMap("--omega 2 --size 6 --seed 3 '" + path + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("omega 2"), std::string::npos) << run.out;
  const GridMap map = loadMap(path);
  EXPECT_EQ(map, generateRandomMap(2, 6, 6, 3));
  EXPECT_EQ(omegaOf(map), 2);
}

TEST(GenerateMapCommand, WidthHeightFractionAndDefaultSeed) {
  const std::string path = tmpPath("rect.txt");
  const CommandResult run = generateMap("--omega=3 --size 6 --width 9 --obstacle-fraction 0.3 '" + path + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const GridMap map = loadMap(path);
  EXPECT_EQ(map.width(), 9);
  EXPECT_EQ(map.height(), 6);
  EXPECT_EQ(map, generateRandomMap(3, 9, 6, 1, 0.3));  // default seed 1

  const CommandResult both = generateMap("--omega 0 --width 5 --height 7 '" + path + "'");
  ASSERT_EQ(both.exit_code, 0) << both.err;
  EXPECT_EQ(loadMap(path), GridMap(5, 7));
}

TEST(GenerateMapCommand, BadArgumentsExitTwoWithUsageAndWriteNothing) {
  const std::string path = tmpPath("never.txt");
  std::remove(path.c_str());
  const char* bad[] = {"--omega 4 --size 6",
                       "--omega -1 --size 6",
                       "--size 6",
                       "--omega 1 --size 3",
                       "--omega 1 --width 8",
                       "--omega 1 --size 6 --seed -3",
                       "--omega 1 --size 6 --seed x",
                       "--omega 1 --size 6 --obstacle-fraction 1",
                       "--omega 1 --size 6 --bogus 1",
                       "--omega"};
  for (const char* args : bad) {
    const CommandResult run = generateMap(std::string(args) + " '" + path + "'");
    EXPECT_EQ(run.exit_code, 2) << args;
    EXPECT_EQ(run.err.rfind("error: ", 0), 0u) << args << ": " << run.err;
    EXPECT_NE(run.err.find("usage: coverage generate-map"), std::string::npos) << args;
    EXPECT_FALSE(exists(path)) << args;
  }
  const CommandResult missing_out = generateMap("--omega 1 --size 6");
  EXPECT_EQ(missing_out.exit_code, 2);
  EXPECT_NE(missing_out.err.find("OUT"), std::string::npos) << missing_out.err;

  const CommandResult bad_extension = generateMap("--omega 1 --size 6 '" + tmpPath("map.unknown") + "'");
  EXPECT_EQ(bad_extension.exit_code, 2);
  EXPECT_EQ(bad_extension.err.rfind("error: ", 0), 0u) << bad_extension.err;
  EXPECT_FALSE(exists(tmpPath("map.unknown")));
}

TEST(GenerateMapCommand, HelpExitsZero) {
  const CommandResult run = generateMap("--help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out.rfind("usage: coverage generate-map", 0), 0u) << run.out;
  EXPECT_TRUE(run.err.empty());
}

}  // namespace
}  // namespace swarm_coverage
