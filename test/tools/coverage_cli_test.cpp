// Runs the built `coverage` binary (COVERAGE_EXECUTABLE) on good and malformed maps.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/shared_maps.h"
#include "tools/cli_runner.h"

namespace {

struct CliRun {
  int code;
  std::string out;
  std::string err;
};

std::string tmpDir() { return swarm_coverage::testing_support::testDir("coverage_cli"); }

std::string readText(const std::string& path) { return swarm_coverage::testing_support::readText(path); }
bool exists(const std::string& path) { return swarm_coverage::testing_support::fileExists(path); }

CliRun coverage(const std::vector<std::string>& args) {
  std::string arguments;
  for (const std::string& a : args) arguments += " " + swarm_coverage::testing_support::shellQuoted(a);
  const swarm_coverage::testing_support::CommandResult result =
      swarm_coverage::testing_support::runCoverage(arguments, "coverage_cli");
  return CliRun{result.exit_code, result.out, result.err};
}

std::string data(const std::string& name) { return std::string(SWARM_COVERAGE_SOURCE_DIR) + "/test/data/maps/" + name; }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

bool startsWith(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

// Every malformed test map and the `FILE:LINE` its error must name (FILE relative to test/data/maps).
struct BadMap {
  const char* map;
  const char* file;
  int line;
};

const BadMap kBadMaps[] = {
    {"thesis_empty.txt", "thesis_empty.txt", 1},
    {"thesis_ragged_rows.txt", "thesis_ragged_rows.txt", 3},
    {"thesis_value_2.txt", "thesis_value_2.txt", 2},
    {"thesis_value_x.txt", "thesis_value_x.txt", 3},
    {"thesis_blank_line_between_rows.txt", "thesis_blank_line_between_rows.txt", 2},
    {"movingai_missing_header.map", "movingai_missing_header.map", 1},
    {"movingai_garbled_height.map", "movingai_garbled_height.map", 2},
    {"movingai_bad_width_number.map", "movingai_bad_width_number.map", 3},
    {"movingai_unsupported_type.map", "movingai_unsupported_type.map", 1},
    {"movingai_missing_map_line.map", "movingai_missing_map_line.map", 4},
    {"movingai_header_only.map", "movingai_header_only.map", 4},
    {"movingai_too_few_rows.map", "movingai_too_few_rows.map", 7},
    {"movingai_too_many_rows.map", "movingai_too_many_rows.map", 7},
    {"movingai_row_length.map", "movingai_row_length.map", 6},
    {"movingai_unknown_character.map", "movingai_unknown_character.map", 6},
    {"movingai_absurd_size.map", "movingai_absurd_size.map", 3},
    {"movingai_zero_width.map", "movingai_zero_width.map", 3},
    {"server_missing_image_key.yaml", "server_missing_image_key.yaml", 0},
    {"server_missing_resolution.yaml", "server_missing_resolution.yaml", 0},
    {"server_missing_occupied_thresh.yaml", "server_missing_occupied_thresh.yaml", 0},
    {"server_bad_resolution.yaml", "server_bad_resolution.yaml", 2},
    {"server_zero_resolution.yaml", "server_zero_resolution.yaml", 2},
    {"server_origin_not_list.yaml", "server_origin_not_list.yaml", 3},
    {"server_origin_two_values.yaml", "server_origin_two_values.yaml", 3},
    {"server_origin_bad_number.yaml", "server_origin_bad_number.yaml", 3},
    {"server_origin_yaw.yaml", "server_origin_yaw.yaml", 3},
    {"server_occupied_thresh_above_1.yaml", "server_occupied_thresh_above_1.yaml", 5},
    {"server_free_thresh_negative.yaml", "server_free_thresh_negative.yaml", 6},
    {"server_free_not_below_occupied.yaml", "server_free_not_below_occupied.yaml", 6},
    {"server_bad_negate.yaml", "server_bad_negate.yaml", 4},
    {"server_bad_mode.yaml", "server_bad_mode.yaml", 7},
    {"server_duplicate_key.yaml", "server_duplicate_key.yaml", 7},
    {"server_nested.yaml", "server_nested.yaml", 7},
    {"server_no_colon.yaml", "server_no_colon.yaml", 7},
    {"server_unterminated_list.yaml", "server_unterminated_list.yaml", 3},
    {"server_unterminated_quote.yaml", "server_unterminated_quote.yaml", 1},
    {"server_random_bytes.yaml", "server_random_bytes.yaml", 2},
    {"server_missing_image_file.yaml", "server_missing_image_file.yaml", 1},
    {"server_image_bad_header.yaml", "server_bad_header.pgm", 2},
    {"server_image_bad_maxval.yaml", "server_bad_maxval.pgm", 3},
    {"server_image_truncated_p5.yaml", "server_truncated_p5.pgm", 0},
    {"server_image_p2_over_maxval.yaml", "server_p2_value_over_maxval.pgm", 5},
    {"server_image_p2_truncated.yaml", "server_p2_truncated.pgm", 6},
    {"server_image_random_bytes.yaml", "server_random_bytes.pgm", 0},
    {"server_image_truncated_png.yaml", "server_truncated.png", 0},
    {"server_image_random_png.yaml", "server_random_bytes.png", 0},
    {"server_image_bad_crc_png.yaml", "server_bad_crc.png", 0},
    {"graph_empty.adj", "graph_empty.adj", 1},
    {"graph_non_square.adj", "graph_non_square.adj", 3},
    {"graph_too_few_rows.adj", "graph_too_few_rows.adj", 1},
    {"graph_bad_value.adj", "graph_bad_value.adj", 3},
    {"graph_asymmetric.adj", "graph_asymmetric.adj", 4},
    {"graph_nonzero_diagonal.adj", "graph_nonzero_diagonal.adj", 2},
    {"graph_too_few_positions.adj", "graph_too_few_positions.pos", 6},
    {"graph_too_many_positions.adj", "graph_too_many_positions.pos", 7},
    {"graph_duplicate_position.adj", "graph_duplicate_position.pos", 6},
    {"graph_negative_position.adj", "graph_negative_position.pos", 6},
    {"graph_position_outside_size.adj", "graph_position_outside_size.pos", 6},
    {"graph_bad_position.adj", "graph_bad_position.pos", 4},
    {"graph_garbled_size_header.adj", "graph_garbled_size_header.pos", 1},
    {"graph_not_neighbours.adj", "graph_not_neighbours.adj", 1},
    {"graph_missing_edge.adj", "graph_missing_edge.adj", 1},
    {"graph_missing_pos_file.adj", "graph_missing_pos_file.pos", 0},
    {"no_such_file.map", "no_such_file.map", 0},
};

TEST(CoverageCli, CheckMapRejectsEveryMalformedMapWithFileAndLine) {
  for (const BadMap& bad : kBadMaps) {
    const CliRun run = coverage({"check-map", data(bad.map)});
    EXPECT_EQ(run.code, 2) << bad.map << ": " << run.err;
    const std::string prefix = "error: " + data(bad.file) + ":" + std::to_string(bad.line) + ": ";
    EXPECT_TRUE(startsWith(run.err, prefix)) << "expected prefix '" << prefix << "', got: " << run.err;
    EXPECT_EQ(run.out, "") << bad.map;
  }
}

TEST(CoverageCli, ConvertOfAMalformedMapWritesNothing) {
  const std::string dir = tmpDir();
  for (const BadMap& bad : kBadMaps) {
    for (const char* out : {"/bad_out.txt", "/bad_out.yaml", "/bad_out.adj"}) {
      const CliRun run = coverage({"convert", data(bad.map), dir + out});
      EXPECT_EQ(run.code, 2) << bad.map << " -> " << out;
      EXPECT_TRUE(startsWith(run.err, "error: " + data(bad.file) + ":" + std::to_string(bad.line) + ": ")) << run.err;
    }
    for (const char* left : {"/bad_out.txt", "/bad_out.yaml", "/bad_out.pgm", "/bad_out.adj", "/bad_out.pos"}) {
      EXPECT_FALSE(exists(dir + left)) << bad.map << " left " << left;
    }
  }
}

TEST(CoverageCli, CheckMapSummarisesTheReadmeMap) {
  const CliRun run = coverage({"check-map", data("thesis_readme.txt")});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "format: thesis grid\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "size: 4x4 (HxW)\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "cell size [m]: 1\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "free cells: 12\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "blocked cells: 4\n")) << run.out;
  // Hand count: 8 horizontal + 6 vertical edges; (0,3) has degree 1, (1,1) degree 3.
  EXPECT_TRUE(contains(run.out, "edges: 14\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "connected components: 1 (largest 12)\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "degree: min 1, max 3")) << run.out;
  EXPECT_EQ(run.err, "");
}

TEST(CoverageCli, CheckMapReportsTheMetricFrameOfMapServerMaps) {
  const CliRun run = coverage({"check-map", data("server_p5.yaml")});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "format: ROS map_server\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "size: 2x3 (HxW)\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "cell size [m]: 0.05\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "origin [m]: -1.5 2.25\n")) << run.out;
  // 254 0 205 / 206 100 255: free (0,0) (1,0) (1,2); one edge (0,0)-(1,0); (1,2) is isolated.
  EXPECT_TRUE(contains(run.out, "free cells: 3\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "edges: 1\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "connected components: 2 (largest 2)\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "degree: min 0, max 1")) << run.out;
}

TEST(CoverageCli, CheckMapOnBerlinReportsTheFreeCellCount) {
  // 47540 = `tail -n +5 Berlin_1_256.map | grep -o '[.GS]' | wc -l`.
  // 17996 = 256 * 256 - 47540.
  const std::string berlin = swarm_coverage::testing_support::movingAiMap("Berlin_1_256.map");
  ASSERT_NE(berlin, "") << "the Moving AI maps (../shared/maps/movingai) are missing";
  const CliRun run = coverage({"check-map", berlin});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "format: Moving AI\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "size: 256x256 (HxW)\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "free cells: 47540\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "blocked cells: 17996\n")) << run.out;
}

TEST(CoverageCli, CheckMapReportsComponentsWithoutStarts) {
  const CliRun run = coverage({"check-map", data("thesis_two_components.txt")});
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "connected components: 2 (largest 2)\n")) << run.out;
  EXPECT_FALSE(contains(run.out, "unreachable")) << run.out;
}

TEST(CoverageCli, CheckMapRefusesUnreachableCellsUnlessAllowed) {
  const std::string map = data("thesis_two_components.txt");
  CliRun run = coverage({"check-map", map, "--start", "0"});
  EXPECT_EQ(run.code, 2);
  EXPECT_EQ(run.err, "error: " + map +
                         ": 2 of 4 free cells are unreachable from the starts (pass --allow-unreachable to cover "
                         "only the reachable part)\n");
  EXPECT_EQ(run.out, "");

  run = coverage({"check-map", map, "--start", "0", "--allow-unreachable"});
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "unreachable free cells: 2 of 4\n")) << run.out;

  run = coverage({"check-map", map, "--start=0", "--start", "5"});
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(contains(run.out, "starts: 0 5\n")) << run.out;
  EXPECT_TRUE(contains(run.out, "unreachable free cells: 0 of 4\n")) << run.out;
}

TEST(CoverageCli, CheckMapRejectsBadStarts) {
  const std::string map = data("thesis_two_components.txt");
  CliRun run = coverage({"check-map", map, "--start", "6"});
  EXPECT_EQ(run.code, 2);
  EXPECT_TRUE(startsWith(run.err, "error: " + map + ": --start 6: start vertex 6 is outside the 2x3 map")) << run.err;

  run = coverage({"check-map", map, "--start", "0", "--start", "4", "--allow-unreachable"});
  EXPECT_EQ(run.code, 2);
  EXPECT_TRUE(startsWith(run.err, "error: " + map + ": --start 4: start vertex 4 (row 1, col 1) is on an obstacle"))
      << run.err;

  run = coverage({"check-map", map, "--start", "-1"});
  EXPECT_EQ(run.code, 2);
  EXPECT_TRUE(contains(run.err, "is not a vertex id")) << run.err;
  EXPECT_TRUE(contains(run.err, "usage: coverage check-map")) << run.err;
}

TEST(CoverageCli, UsageErrorsAndHelp) {
  CliRun run = coverage({"check-map", "--help"});
  EXPECT_EQ(run.code, 0);
  EXPECT_TRUE(startsWith(run.out, "usage: coverage check-map MAP")) << run.out;
  run = coverage({"convert", "-h"});
  EXPECT_EQ(run.code, 0);
  EXPECT_TRUE(startsWith(run.out, "usage: coverage convert IN OUT")) << run.out;

  struct Bad {
    std::vector<std::string> args;
    const char* message;
  };
  const std::string map = data("thesis_readme.txt");
  const Bad bad[] = {
      {{"check-map"}, "error: coverage check-map: missing MAP"},
      {{"check-map", map, "--frobnicate"}, "error: coverage check-map: unknown option '--frobnicate'"},
      {{"check-map", map, "--start"}, "error: coverage check-map: option --start needs a value"},
      {{"check-map", map, "--allow-unreachable=yes"}, "error: coverage check-map: option --allow-unreachable takes"},
      {{"check-map", map, map}, "error: coverage check-map: unexpected argument"},
      {{"convert"}, "error: coverage convert: missing IN and OUT"},
      {{"convert", map}, "error: coverage convert: missing OUT"},
      {{"convert", map, "a.txt", "b.txt"}, "error: coverage convert: unexpected argument 'b.txt'"},
      {{"convert", "--x", map, "a.txt"}, "error: coverage convert: unknown option '--x'"},
  };
  for (const Bad& b : bad) {
    run = coverage(b.args);
    EXPECT_EQ(run.code, 2) << b.message;
    EXPECT_TRUE(startsWith(run.err, b.message)) << run.err;
    EXPECT_TRUE(contains(run.err, "usage: coverage ")) << run.err;
  }
}

TEST(CoverageCli, ConvertBetweenFormats) {
  const std::string dir = tmpDir();
  std::system(("rm -f '" + dir + "'/conv_*").c_str());
  CliRun run = coverage({"convert", data("movingai_small.map"), dir + "/conv_a.txt"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(readText(dir + "/conv_a.txt"), "0 1 0 0\n1 1 1 0\n0 0 0 0\n");

  run = coverage({"convert", dir + "/conv_a.txt", dir + "/conv_b.yaml"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(exists(dir + "/conv_b.pgm"));
  run = coverage({"convert", dir + "/conv_b.yaml", dir + "/conv_c.adj"});
  ASSERT_EQ(run.code, 0) << run.err;
  run = coverage({"convert", dir + "/conv_c.adj", dir + "/conv_d.map"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(readText(dir + "/conv_d.map"), "type octile\nheight 3\nwidth 4\nmap\n.@..\n@@@.\n....\n");

  // map_server keeps the metric frame.
  run = coverage({"convert", data("server_p5.yaml"), dir + "/conv_e.yaml"});
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_TRUE(contains(readText(dir + "/conv_e.yaml"), "resolution: 0.05\norigin: [-1.5, 2.25, 0.0]\n"));
}

TEST(CoverageCli, ConvertRefusesUnsupportedOutputsAndWritesNothing) {
  const std::string dir = tmpDir();
  CliRun run = coverage({"convert", data("thesis_readme.txt"), dir + "/refused.png"});
  EXPECT_EQ(run.code, 2);
  EXPECT_TRUE(startsWith(run.err, "error: " + dir + "/refused.png:0: unknown map format '.png'")) << run.err;
  EXPECT_FALSE(exists(dir + "/refused.png"));

  const std::string berlin = swarm_coverage::testing_support::movingAiMap("Berlin_1_256.map");
  ASSERT_NE(berlin, "") << "the Moving AI maps (../shared/maps/movingai) are missing";
  run = coverage({"convert", berlin, dir + "/refused.adj"});
  EXPECT_EQ(run.code, 2);
  EXPECT_TRUE(contains(run.err, "47540 free cells")) << run.err;
  EXPECT_FALSE(exists(dir + "/refused.adj"));
  EXPECT_FALSE(exists(dir + "/refused.pos"));

  run = coverage({"convert", data("thesis_readme.txt"), dir + "/no/such/dir/refused.txt"});
  EXPECT_EQ(run.code, 2);
  EXPECT_TRUE(contains(run.err, "cannot create")) << run.err;
}

}  // namespace
