// The command-line contract across subcommands (review items 12, 13, 18, 19, 20, 21, 23, 25): option values,
// the robot-count and time-limit caps, start lists, fault messages, UTF-8 output and the --help texts.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tools/cli_runner.h"

namespace swarm_coverage {
namespace {

using testing_support::CommandResult;
using testing_support::shellQuoted;

std::string tmpPath(const std::string& name) { return testing_support::testTmpPath("cli_contract_" + name); }

/// Writes a thesis-format grid ('#' blocked, '.' free) to a test file and returns its path.
std::string writeMap(const std::string& name, const std::vector<std::string>& rows) {
  const std::string path = tmpPath(name);
  std::ofstream out(path);
  for (const std::string& row : rows) {
    for (std::size_t c = 0; c < row.size(); ++c) out << (c ? " " : "") << (row[c] == '#' ? '1' : '0');
    out << "\n";
  }
  return path;
}

CommandResult coverage(const std::string& args) { return testing_support::runCoverage(args, "cli_contract"); }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// The "start" values of the result JSON, in robot order.
std::vector<int> startsOf(const std::string& json) {
  std::vector<int> starts;
  std::size_t at = 0;
  while ((at = json.find("\"start\":", at)) != std::string::npos) {
    at += 8;
    starts.push_back(std::stoi(json.substr(at)));
  }
  return starts;
}

TEST(CliContract, AnOptionIsNeverTheValueOfTheOptionBeforeIt) {
  const std::string map = shellQuoted(writeMap("free2.txt", {"..", ".."}));
  const std::string out = tmpPath("swallow.json");
  std::remove(out.c_str());
  CommandResult run = coverage("plan --map --robots 3 --out " + shellQuoted(out));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(contains(run.err, "option --map needs a value")) << run.err;
  run = coverage("online --map " + map + " --robots --algorithm nc --out " + shellQuoted(out));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(contains(run.err, "option --robots needs a value")) << run.err;
  run = coverage("robots --map " + map + " --max-robots 2 --weights --seed 3");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(contains(run.err, "option --weights needs a value")) << run.err;
  EXPECT_FALSE(testing_support::fileExists(out));
  // --name=VALUE still takes any value, and a single dash is not an option prefix.
  run = coverage("plan --map=--no-such-map --robots 1 --out " + shellQuoted(out));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(contains(run.err, "--no-such-map")) << run.err;
  EXPECT_FALSE(contains(run.err, "needs a value")) << run.err;
  run = coverage("robots --map " + map + " --max-robots 2 --seed -1");
  EXPECT_TRUE(contains(run.err, "--seed '-1'")) << run.err;
}

TEST(CliContract, TimeLimitIsCapped) {
  const std::string map = shellQuoted(writeMap("free2.txt", {"..", ".."}));
  const std::string out = tmpPath("time_limit.json");
  for (const char* limit : {"1e12", "1e300", "1000001"}) {
    CommandResult run = coverage("plan --map " + map + " --robots 1 --time-limit " + limit + " --out " + out);
    EXPECT_EQ(run.exit_code, 2) << limit;
    EXPECT_TRUE(contains(run.err, std::string("--time-limit '") + limit + "' must be a number in [0, 1e+06]"))
        << run.err;
    run = coverage("robots --map " + map + " --max-robots 1 --time-limit " + limit);
    EXPECT_EQ(run.exit_code, 2) << limit;
    EXPECT_TRUE(contains(run.err, "--time-limit")) << run.err;
  }
  // The cap itself is accepted (this 2x2 square is solved to its lower bound 4 at once, so no waiting).
  const CommandResult run = coverage("plan --map " + map + " --robots 1 --time-limit 1e6 --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(contains(testing_support::readText(out), "\"max_length\":4")) << testing_support::readText(out);
  const CommandResult help = coverage("plan --help");
  EXPECT_TRUE(contains(help.out, "at most 1e+06")) << help.out;
}

TEST(CliContract, RobotCountsAreCappedEverywhere) {
  const std::string map = shellQuoted(writeMap("free2.txt", {"..", ".."}));
  const std::string out = shellQuoted(tmpPath("robots_cap.json"));
  const std::vector<std::string> commands = {
      "plan --map " + map + " --robots 2000000000 --out " + out,
      "plan --map " + map + " --robots 1001 --out " + out,
      "robots --map " + map + " --max-robots 1000000",
      "online --map " + map + " --robots 100000 --algorithm nc --out " + out,
      "online --map " + map + " --robots 1001 --algorithm nc --out " + out,
  };
  for (const std::string& command : commands) {
    const CommandResult run = coverage(command);
    EXPECT_EQ(run.exit_code, 2) << command;
    EXPECT_TRUE(contains(run.err, "must be an integer in 1..1000\n")) << command << "\n" << run.err;
  }
  // The cap itself works: 1000 robots at cell 0 of a 2x2 square.
  CommandResult run = coverage("plan --map " + map + " --robots 1000 --time-limit 0.1 --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  run = coverage("online --map " + map + " --robots 1000 --algorithm nc --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(startsOf(testing_support::readText(tmpPath("robots_cap.json"))).size(), 1000u);
}

TEST(CliContract, StartListsAreOneForAllOrOnePerRobot) {
  const std::string map = shellQuoted(writeMap("free3.txt", {"...", "...", "..."}));
  const std::string out = tmpPath("starts.json");
  CommandResult run = coverage("plan --map " + map + " --robots 3 --starts 4 --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(startsOf(testing_support::readText(out)), (std::vector<int>{4, 4, 4}));
  run = coverage("plan --map " + map + " --robots 2 --starts '0, 8' --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(startsOf(testing_support::readText(out)), (std::vector<int>{0, 8}));
  run = coverage("online --map " + map + " --robots 3 --algorithm nc --starts ' 2 , 6,7' --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(startsOf(testing_support::readText(out)), (std::vector<int>{2, 6, 7}));
  run = coverage("online --map " + map + " --robots 2 --algorithm nc --starts 5 --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(startsOf(testing_support::readText(out)), (std::vector<int>{5, 5}));

  const std::vector<std::pair<std::string, std::string>> bad = {
      {"plan --map " + map + " --robots 3 --starts 0,1 --out " + out, "2 starts for 3 robots"},
      {"plan --map " + map + " --robots 2 --starts 0,,1 --out " + out, "empty element in '0,,1'"},
      {"online --map " + map + " --robots 2 --algorithm nc --starts 0,-1 --out " + out, "'-1' is not a vertex id"},
      {"online --map " + map + " --robots 2 --algorithm nc --starts 0,1,2 --out " + out, "3 starts for 2 robots"},
  };
  for (const auto& b : bad) {
    run = coverage(b.first);
    EXPECT_EQ(run.exit_code, 2) << b.first;
    EXPECT_TRUE(contains(run.err, b.second)) << b.first << "\n" << run.err;
  }
}

TEST(CliContract, OnlineNamesWhyARunIsIncomplete) {
  const std::string map = shellQuoted(writeMap("free3.txt", {"...", "...", "..."}));
  const std::string out = shellQuoted(tmpPath("fail.json"));
  const std::string base = "online --map " + map + " --robots 3 --algorithm nc --out " + out;
  CommandResult run = coverage(base + " --fail 0:0 --fail 1:0 --fail 2:0");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(contains(run.err, "all 3 robots failed (--fail)")) << run.err;
  EXPECT_FALSE(contains(run.err, "budget")) << run.err;
  run = coverage(base + " --fail 0:2 --fail 1:1 --fail 2:3 --async");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(contains(run.err, "all 3 robots failed (--fail)")) << run.err;
  // Robot 2 keeps working: the step budget is what ends it.
  run = coverage(base + " --fail 0:0 --fail 1:0 --max-steps 2");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(contains(run.err, "budget --max-steps 2 used up")) << run.err;
  EXPECT_FALSE(contains(run.err, "failed")) << run.err;

  run = coverage(base + " --fail 1:-3");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(contains(run.err, "--fail '1:-3'")) << run.err;
  EXPECT_TRUE(contains(run.err, "AT '-3' must be a number >= 0")) << run.err;
  EXPECT_FALSE(contains(run.err, "1e+15")) << run.err;
  run = coverage(base + " --fail 3:1");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(contains(run.err, "--fail '3:1': ROBOT '3' must be an integer in 0..2")) << run.err;
}

TEST(CliContract, RefusesAllZeroWeightsAndExplainsAnUnreadableMatrix) {
  const std::string map = shellQuoted(writeMap("free2.txt", {"..", ".."}));
  CommandResult run = coverage("robots --map " + map + " --max-robots 2 --weights 0,0,0");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(contains(run.err, "--weights '0,0,0': at least one weight must be positive")) << run.err;
  run = coverage("robots --map " + map + " --max-robots 2 --weights 0,0,1 --time-limit 0.05");
  EXPECT_EQ(run.exit_code, 0) << run.err;

  const std::string missing = tmpPath("no_such_matrix.txt");
  std::remove(missing.c_str());
  run = coverage("online --map " + map + " --robots 1 --algorithm pg --transition-matrix " + shellQuoted(missing) +
                 " --out " + shellQuoted(tmpPath("pg.json")));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(contains(run.err, "--transition-matrix file " + missing + ": No such file or directory")) << run.err;
}

TEST(CliContract, ResultJsonIsValidUtf8ForAnyFileName) {
  const std::string map = writeMap("latin1_\xE9.txt", {"..", ".."});  // a Latin-1 e-acute: not UTF-8
  const std::string out = tmpPath("latin1.json");
  const CommandResult run = coverage("plan --map " + shellQuoted(map) + " --robots 1 --out " + shellQuoted(out));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string json = testing_support::readText(out);
  EXPECT_TRUE(contains(json, "latin1_\\ufffd.txt\"")) << json;
  EXPECT_FALSE(contains(json, "\xE9")) << "a raw non-UTF-8 byte in the JSON";
  for (unsigned char c : json) EXPECT_LT(c, 0x80) << "this JSON has no reason for non-ASCII bytes";
}

/// The options ("--name") a --help text describes on lines of their own ("  --name ..." or "  -h, --help").
std::set<std::string> describedOptions(const std::string& help) {
  std::set<std::string> options;
  std::istringstream in(help);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string word;
    // "--name VALUE  text", "--a, --b" or "--width W, --height H" (two options on one line).
    while (words >> word && word.compare(0, 2, "--") == 0) {
      options.insert(word.substr(0, word.find_first_of(",=")));
      if (word.back() == ',') continue;
      if (!(words >> word) || word.back() != ',') break;
    }
  }
  return options;
}

TEST(CliContract, TopLevelHelpGivesEverySubcommandsFullSynopsis) {
  const CommandResult top = coverage("--help");
  ASSERT_EQ(top.exit_code, 0);
  EXPECT_TRUE(contains(top.out, "-h | --help")) << top.out;
  const std::vector<std::string> subcommands = {"check-map", "convert", "generate-map",      "online",
                                                "plan",      "robots",  "experiments-online"};
  for (std::size_t i = 0; i < subcommands.size(); ++i) {
    const std::string& name = subcommands[i];
    const CommandResult help = coverage(name + " --help");
    ASSERT_EQ(help.exit_code, 0) << name;
    EXPECT_TRUE(contains(help.out, "\n  -h, --help ")) << name << " --help lacks -h/--help:\n" << help.out;
    EXPECT_EQ(coverage(name + " -h").out, help.out) << name;
    // This subcommand's part of the top-level help: from "\n  NAME " up to the next subcommand's.
    const std::size_t begin = top.out.find("\n  " + name + " ");
    ASSERT_NE(begin, std::string::npos) << name << "\n" << top.out;
    const std::size_t end =
        i + 1 < subcommands.size() ? top.out.find("\n  " + subcommands[i + 1] + " ") : top.out.size();
    const std::string part = top.out.substr(begin, end - begin);
    const std::set<std::string> options = describedOptions(help.out);
    if (name != "convert") {
      EXPECT_GE(options.size(), 2u) << name << ": found too few options in\n" << help.out;
    }
    for (const std::string& option : options) {
      if (option == "--help") continue;
      EXPECT_TRUE(contains(part, option + " ") || contains(part, option + "]") || contains(part, option + "\n"))
          << "coverage --help lacks " << name << " " << option << ":\n"
          << part;
    }
  }
}

}  // namespace
}  // namespace swarm_coverage
