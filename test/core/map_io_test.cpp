#include "swarm_coverage/core/map_io.h"

#include <dirent.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "common/test_folders.h"
#include "format_test_helpers.h"
#include "swarm_coverage/core/file_paths.h"

namespace swarm_coverage {
namespace {

using test::blockedCells;
using test::fileExists;
using test::mapData;
using testing_support::freshTestDir;

std::vector<std::string> listDir(const std::string& dir) {
  std::vector<std::string> names;
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return names;
  while (const dirent* entry = ::readdir(d)) {
    const std::string name = entry->d_name;
    if (name != "." && name != "..") names.push_back(name);
  }
  ::closedir(d);
  std::sort(names.begin(), names.end());
  return names;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

GridMap sampleMap() {
  GridMap map(5, 4);
  for (VertexId id : {0, 6, 7, 13, 19}) map.setBlocked(id, true);
  return map;
}

TEST(MapIo, FormatFromPathUsesTheExtension) {
  EXPECT_EQ(formatFromPath("a/b.txt"), MapFormat::kThesisGrid);
  EXPECT_EQ(formatFromPath("b.grid"), MapFormat::kThesisGrid);
  EXPECT_EQ(formatFromPath("B.MAP"), MapFormat::kMovingAi);
  EXPECT_EQ(formatFromPath("x.yaml"), MapFormat::kMapServer);
  EXPECT_EQ(formatFromPath("x.yml"), MapFormat::kMapServer);
  EXPECT_EQ(formatFromPath("x.adj"), MapFormat::kAdjacencyGraph);
  EXPECT_MAP_ERROR(formatFromPath("x.png"), "x.png", 0, "unknown map format '.png'");
  EXPECT_MAP_ERROR(formatFromPath("dir.map/x"), "dir.map/x", 0, "(no extension)");
  EXPECT_EQ(positionPathOf("maps/a.b.adj"), "maps/a.b.pos");
  EXPECT_STREQ(formatName(MapFormat::kMovingAi), "Moving AI");
}

TEST(MapIo, MapFormatErrorWhatIsFileLineReason) {
  const MapFormatError e("m.txt", 3, "bad");
  EXPECT_STREQ(e.what(), "m.txt:3: bad");
  EXPECT_EQ(e.file(), "m.txt");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.reason(), "bad");
}

TEST(MapIo, LoadsEveryFormatFromFiles) {
  const GridMap readme = loadMap(mapData("thesis_readme.txt"));
  EXPECT_EQ(blockedCells(readme), (std::vector<VertexId>{6, 7, 10, 11}));

  const GridMap moving_ai = loadMap(mapData("movingai_small.map"));
  EXPECT_EQ(moving_ai.width(), 4);
  EXPECT_EQ(blockedCells(moving_ai), (std::vector<VertexId>{1, 4, 5, 6}));
  EXPECT_EQ(blockedCells(loadMap(mapData("movingai_crlf_no_final_newline.map"))), (std::vector<VertexId>{1, 5}));

  // server_p5.pgm: 254 0 205 / 206 100 255 (see make_test_maps.py): 0, 205 and 100 are blocked.
  const GridMap server = loadMap(mapData("server_p5.yaml"));
  EXPECT_EQ(server.width(), 3);
  EXPECT_EQ(server.height(), 2);
  EXPECT_EQ(blockedCells(server), (std::vector<VertexId>{1, 2, 4}));
  EXPECT_DOUBLE_EQ(server.cellSize(), 0.05);
  EXPECT_DOUBLE_EQ(server.originX(), -1.5);
  EXPECT_DOUBLE_EQ(server.originY(), 2.25);
  EXPECT_EQ(blockedCells(loadMap(mapData("server_negate.yaml"))), (std::vector<VertexId>{0, 2, 3, 4, 5}));
  // P2 maxval 15: 15 0 14 / 7 15 0 -> 255 0 238 / 119 255 0.
  EXPECT_EQ(blockedCells(loadMap(mapData("server_p2.yaml"))), (std::vector<VertexId>{1, 3, 5}));
  EXPECT_EQ(blockedCells(loadMap(mapData("server_p5_16bit.yaml"))), (std::vector<VertexId>{1}));
  // gray: 255 0 / 206 100 -> blocked 1 and 3 (100 is unknown).
  EXPECT_EQ(blockedCells(loadMap(mapData("server_gray.yaml"))), (std::vector<VertexId>{1, 3}));
  EXPECT_DOUBLE_EQ(loadMap(mapData("server_gray.yaml")).cellSize(), 0.5);
  EXPECT_EQ(blockedCells(loadMap(mapData("server_gray_interlaced.yaml"))), (std::vector<VertexId>{1, 3}));
  EXPECT_EQ(blockedCells(loadMap(mapData("server_gray16.yaml"))), (std::vector<VertexId>{1}));
  EXPECT_EQ(blockedCells(loadMap(mapData("server_gray_1bit.yaml"))), (std::vector<VertexId>{1, 4, 5, 6, 7}));
  EXPECT_EQ(blockedCells(loadMap(mapData("server_gray_alpha.yaml"))), (std::vector<VertexId>{1}));
  EXPECT_EQ(blockedCells(loadMap(mapData("server_rgb.yaml"))), (std::vector<VertexId>{1, 2}));
  EXPECT_EQ(blockedCells(loadMap(mapData("server_rgba.yaml"))), (std::vector<VertexId>{1}));
  EXPECT_EQ(blockedCells(loadMap(mapData("server_palette.yaml"))), (std::vector<VertexId>{1}));

  const GridMap graph = loadMap(mapData("graph_small.adj"));
  EXPECT_EQ(graph.height(), 3);
  EXPECT_EQ(blockedCells(graph), (std::vector<VertexId>{2, 6, 7, 8}));
  EXPECT_EQ(blockedCells(loadMap(mapData("graph_no_size_header_crlf.adj"))), (std::vector<VertexId>{2}));
}

// Every malformed test file: the file the error names (suffix), the line and a key phrase.
struct BadFile {
  const char* map;
  const char* file;
  int line;
  const char* phrase;
};

const BadFile kBadFiles[] = {
    {"thesis_empty.txt", "thesis_empty.txt", 1, "empty file"},
    {"thesis_ragged_rows.txt", "thesis_ragged_rows.txt", 3, "expected 3 cells"},
    {"thesis_value_2.txt", "thesis_value_2.txt", 2, "'2'"},
    {"thesis_value_x.txt", "thesis_value_x.txt", 3, "'x'"},
    {"thesis_blank_line_between_rows.txt", "thesis_blank_line_between_rows.txt", 2, "blank line"},
    {"movingai_missing_header.map", "movingai_missing_header.map", 1, "garbled header"},
    {"movingai_garbled_height.map", "movingai_garbled_height.map", 2, "garbled header"},
    {"movingai_bad_width_number.map", "movingai_bad_width_number.map", 3, "not an integer"},
    {"movingai_unsupported_type.map", "movingai_unsupported_type.map", 1, "unsupported map type"},
    {"movingai_missing_map_line.map", "movingai_missing_map_line.map", 4, "expected 'map'"},
    {"movingai_header_only.map", "movingai_header_only.map", 4, "missing header line 'map'"},
    {"movingai_too_few_rows.map", "movingai_too_few_rows.map", 7, "too few rows"},
    {"movingai_too_many_rows.map", "movingai_too_many_rows.map", 7, "too many rows"},
    {"movingai_row_length.map", "movingai_row_length.map", 6, "header says width 3"},
    {"movingai_unknown_character.map", "movingai_unknown_character.map", 6, "unknown character 'x'"},
    {"movingai_absurd_size.map", "movingai_absurd_size.map", 3, "too large"},
    {"movingai_zero_width.map", "movingai_zero_width.map", 3, "must be positive"},
    {"server_missing_image_key.yaml", "server_missing_image_key.yaml", 0, "missing required key 'image'"},
    {"server_missing_resolution.yaml", "server_missing_resolution.yaml", 0, "'resolution'"},
    {"server_missing_occupied_thresh.yaml", "server_missing_occupied_thresh.yaml", 0, "'occupied_thresh'"},
    {"server_bad_resolution.yaml", "server_bad_resolution.yaml", 2, "bad number 'fast'"},
    {"server_zero_resolution.yaml", "server_zero_resolution.yaml", 2, "must be > 0"},
    {"server_origin_not_list.yaml", "server_origin_not_list.yaml", 3, "[x, y, yaw]"},
    {"server_origin_two_values.yaml", "server_origin_two_values.yaml", 3, "[x, y, yaw]"},
    {"server_origin_bad_number.yaml", "server_origin_bad_number.yaml", 3, "bad number 'y'"},
    {"server_origin_yaw.yaml", "server_origin_yaw.yaml", 3, "yaw != 0 not supported"},
    {"server_occupied_thresh_above_1.yaml", "server_occupied_thresh_above_1.yaml", 5, "outside [0, 1]"},
    {"server_free_thresh_negative.yaml", "server_free_thresh_negative.yaml", 6, "outside [0, 1]"},
    {"server_free_not_below_occupied.yaml", "server_free_not_below_occupied.yaml", 6, "smaller than"},
    {"server_bad_negate.yaml", "server_bad_negate.yaml", 4, "bad negate"},
    {"server_bad_mode.yaml", "server_bad_mode.yaml", 7, "bad mode"},
    {"server_duplicate_key.yaml", "server_duplicate_key.yaml", 7, "duplicate key"},
    {"server_nested.yaml", "server_nested.yaml", 7, "has no value"},
    {"server_no_colon.yaml", "server_no_colon.yaml", 7, "expected 'key: value'"},
    {"server_unterminated_list.yaml", "server_unterminated_list.yaml", 3, "unterminated list"},
    {"server_unterminated_quote.yaml", "server_unterminated_quote.yaml", 1, "unterminated quoted"},
    {"server_random_bytes.yaml", "server_random_bytes.yaml", 2, "expected 'key: value'"},
    {"server_missing_image_file.yaml", "server_missing_image_file.yaml", 1, "cannot read image"},
    {"server_image_bad_header.yaml", "server_bad_header.pgm", 2, "bad PGM height 'x'"},
    {"server_image_bad_maxval.yaml", "server_bad_maxval.pgm", 3, "maxval"},
    {"server_image_truncated_p5.yaml", "server_truncated_p5.pgm", 0, "truncated PGM pixel data"},
    {"server_image_p2_over_maxval.yaml", "server_p2_value_over_maxval.pgm", 5, "> maxval 15"},
    {"server_image_p2_truncated.yaml", "server_p2_truncated.pgm", 6, "expected 4 values, found 3"},
    {"server_image_random_bytes.yaml", "server_random_bytes.pgm", 0, "unsupported image format"},
    {"server_image_truncated_png.yaml", "server_truncated.png", 0, "truncated"},
    {"server_image_random_png.yaml", "server_random_bytes.png", 0, "PNG"},
    {"server_image_bad_crc_png.yaml", "server_bad_crc.png", 0, "CRC error"},
    {"graph_empty.adj", "graph_empty.adj", 1, "empty adjacency matrix"},
    {"graph_non_square.adj", "graph_non_square.adj", 3, "non-square"},
    {"graph_too_few_rows.adj", "graph_too_few_rows.adj", 1, "non-square"},
    {"graph_bad_value.adj", "graph_bad_value.adj", 3, "bad matrix value '2'"},
    {"graph_asymmetric.adj", "graph_asymmetric.adj", 4, "asymmetric"},
    {"graph_nonzero_diagonal.adj", "graph_nonzero_diagonal.adj", 2, "nonzero diagonal"},
    {"graph_too_few_positions.adj", "graph_too_few_positions.pos", 6, "position count 4 != 5"},
    {"graph_too_many_positions.adj", "graph_too_many_positions.pos", 7, "position count 6 != 5"},
    {"graph_duplicate_position.adj", "graph_duplicate_position.pos", 6, "duplicate position"},
    {"graph_negative_position.adj", "graph_negative_position.pos", 6, "negative position"},
    {"graph_position_outside_size.adj", "graph_position_outside_size.pos", 6, "outside the 2x2 grid"},
    {"graph_bad_position.adj", "graph_bad_position.pos", 4, "bad col 'zero'"},
    {"graph_garbled_size_header.adj", "graph_garbled_size_header.pos", 1, "expected 'size H W'"},
    {"graph_not_neighbours.adj", "graph_not_neighbours.adj", 1, "not 4-neighbours"},
    {"graph_missing_edge.adj", "graph_missing_edge.adj", 1, "not joined by an edge"},
    {"graph_missing_pos_file.adj", "graph_missing_pos_file.pos", 0, "cannot read the position file"},
};

TEST(MapIo, EveryMalformedTestFileGivesItsFileLineAndReason) {
  for (const BadFile& bad : kBadFiles) {
    EXPECT_MAP_ERROR(loadMap(mapData(bad.map)), bad.file, bad.line, bad.phrase);
  }
}

TEST(MapIo, MissingFilesAndDirectories) {
  EXPECT_MAP_ERROR(loadMap(mapData("no_such_map.txt")), "no_such_map.txt", 0, "cannot read");
  const std::string dir = freshTestDir("map_io_dir.map");
  EXPECT_MAP_ERROR(loadMap(dir), "map_io_dir.map", 0, "is a directory");
}

TEST(MapIo, ImagePathsAreRelativeToTheYamlOrAbsolute) {
  const std::string dir = freshTestDir("map_io_absolute");
  writeText(dir + "/abs.yaml", "image: " + mapData("server_gray.png") +
                                   "\nresolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  EXPECT_EQ(blockedCells(loadMap(dir + "/abs.yaml")), (std::vector<VertexId>{1, 3}));
}

TEST(MapIo, RoundTripThroughEveryFormat) {
  const std::string dir = freshTestDir("map_io_round_trip");
  const GridMap map = sampleMap();
  for (const char* name : {"/m.txt", "/m.grid", "/m.map", "/m.adj"}) {
    saveMap(map, dir + name);
    EXPECT_EQ(loadMap(dir + name), map) << name;
  }
  GridMap metric = map;
  metric.setCellSize(0.35);
  metric.setOrigin(-12.5, 7.125);
  saveMap(metric, dir + "/m.yaml");
  EXPECT_EQ(loadMap(dir + "/m.yaml"), metric);
  EXPECT_EQ(listDir(dir), (std::vector<std::string>{"m.adj", "m.grid", "m.map", "m.pgm", "m.pos", "m.txt", "m.yaml"}));
  EXPECT_NE(readText(dir + "/m.yaml").find("image: m.pgm\n"), std::string::npos);
}

TEST(MapIo, AdjacencyRoundTripKeepsBlockedBorders) {
  const std::string dir = freshTestDir("map_io_borders");
  GridMap map(4, 4, true);
  map.setBlocked(1, 1, false);
  map.setBlocked(1, 2, false);
  saveMap(map, dir + "/b.adj");
  EXPECT_EQ(loadMap(dir + "/b.adj"), map);
}

TEST(MapIo, FailedSavesLeaveNothingBehind) {
  const std::string dir = freshTestDir("map_io_failures");
  // Too many free cells for the dense adjacency matrix: no .adj, no .pos, no temporaries.
  EXPECT_MAP_ERROR(saveMap(GridMap(200, 100), dir + "/big.adj"), "big.adj", 0, "at most 10000 free cells");
  EXPECT_TRUE(listDir(dir).empty());
  // An existing file is left as it was.
  writeText(dir + "/keep.adj", "old");
  EXPECT_THROW(saveMap(GridMap(200, 100), dir + "/keep.adj"), MapFormatError);
  EXPECT_EQ(readText(dir + "/keep.adj"), "old");
  EXPECT_EQ(listDir(dir), (std::vector<std::string>{"keep.adj"}));
  // Unwritable places and unknown formats.
  EXPECT_MAP_ERROR(saveMap(sampleMap(), dir + "/no/such/dir/m.map"), "m.map", 0, "cannot create");
  EXPECT_MAP_ERROR(saveMap(sampleMap(), dir + "/m.png"), "m.png", 0, "unknown map format");
  EXPECT_MAP_ERROR(saveMap(GridMap(), dir + "/e.yaml"), "e.yaml", 0, "no cells");
  EXPECT_MAP_ERROR(saveMap(GridMap(), dir + "/e.txt"), "e.txt", 0, "no cells");
  EXPECT_EQ(listDir(dir), (std::vector<std::string>{"keep.adj"}));
  // The target is a directory: the rename fails and both temporaries of the map_server pair are removed.
  makeDirectories(dir + "/d.yaml");
  EXPECT_MAP_ERROR(saveMap(sampleMap(), dir + "/d.yaml"), "d.yaml", 0, "cannot rename");
  EXPECT_EQ(listDir(dir), (std::vector<std::string>{"d.yaml", "keep.adj"}));
}

}  // namespace
}  // namespace swarm_coverage
