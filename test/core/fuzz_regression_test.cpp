// Replays the inputs the fuzzers found (test/data/fuzz_regressions/<parser>/) and the corpus entries kept
// from their runs (test/fuzz/corpus/<parser>/): each must give a map or a MapFormatError, nothing else.
#include <dirent.h>
#include <gtest/gtest.h>

#include <exception>
#include <fstream>
#include <functional>
#include <sstream>

#include "swarm_coverage/core/adjacency_graph_format.h"
#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/map_server_format.h"
#include "swarm_coverage/core/moving_ai_format.h"
#include "swarm_coverage/core/thesis_grid_format.h"

namespace swarm_coverage {
namespace {

std::vector<std::string> filesIn(const std::string& dir) {
  std::vector<std::string> paths;
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return paths;
  while (const dirent* entry = ::readdir(d)) {
    const std::string name = entry->d_name;
    if (name[0] != '.') paths.push_back(dir + "/" + name);
  }
  ::closedir(d);
  return paths;
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// Feeds every stored input of `parser` to `parse`; returns how many there were.
int replay(const std::string& parser, const std::function<void(const std::string&)>& parse) {
  const std::string root = SWARM_COVERAGE_SOURCE_DIR;
  int count = 0;
  for (const std::string& dir :
       {root + "/test/data/fuzz_regressions/" + parser, root + "/test/fuzz/corpus/" + parser}) {
    for (const std::string& path : filesIn(dir)) {
      ++count;
      try {
        parse(readBytes(path));
      } catch (const MapFormatError&) {
      } catch (const std::exception& e) {
        ADD_FAILURE() << path << ": not a MapFormatError: " << e.what();
      }
    }
  }
  return count;
}

GridMap imageMap(const GrayImage& image) {
  MapServerMetadata metadata;
  metadata.resolution = 0.05;
  return mapFromImage(image, metadata);
}

TEST(FuzzRegression, ThesisGrid) {
  EXPECT_GT(replay("thesis_grid", [](const std::string& s) { parseThesisGrid(s, "fuzz.txt"); }), 0);
}

TEST(FuzzRegression, MovingAi) {
  EXPECT_GT(replay("moving_ai", [](const std::string& s) { parseMovingAi(s, "fuzz.map"); }), 0);
}

TEST(FuzzRegression, MapServerYaml) {
  EXPECT_GT(replay("map_server_yaml", [](const std::string& s) { parseMapServerYaml(s, "fuzz.yaml"); }), 0);
}

TEST(FuzzRegression, Pgm) {
  EXPECT_GT(replay("pgm", [](const std::string& s) { imageMap(parsePgm(s, "fuzz.pgm")); }), 0);
}

TEST(FuzzRegression, Png) {
  EXPECT_GT(replay("png", [](const std::string& s) { imageMap(parsePng(s, "fuzz.png")); }), 0);
}

TEST(FuzzRegression, AdjacencyGraph) {
  // As in test/fuzz/adjacency_graph_fuzz.cpp: the .adj text, a NUL byte, the .pos text.
  EXPECT_GT(replay("adjacency_graph",
                   [](const std::string& s) {
                     const std::size_t nul = s.find('\0');
                     parseAdjacencyGraph(s.substr(0, nul), nul == std::string::npos ? "" : s.substr(nul + 1),
                                         "fuzz.adj", "fuzz.pos");
                   }),
            0);
}

}  // namespace
}  // namespace swarm_coverage
