// Helpers for the map format tests (test/core/*format*_test.cpp, map_io_test.cpp).
#pragma once

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>
#include <vector>

#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/core/map_io.h"

namespace swarm_coverage {
namespace test {

/// Path of a file in test/data/maps.
inline std::string mapData(const std::string& name) {
  return std::string(SWARM_COVERAGE_SOURCE_DIR) + "/test/data/maps/" + name;
}

inline bool fileExists(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

/// Ids of the blocked cells, in increasing order.
inline std::vector<VertexId> blockedCells(const GridMap& map) {
  std::vector<VertexId> ids;
  for (VertexId id = 0; id < map.cellCount(); ++id) {
    if (map.isBlocked(id)) ids.push_back(id);
  }
  return ids;
}

/// Checks that `error` is at `line` of a file whose name ends with `file_suffix` and mentions `phrase`.
inline testing::AssertionResult isMapError(const MapFormatError& error, const std::string& file_suffix, int line,
                                           const std::string& phrase) {
  const std::string& file = error.file();
  if (file.size() < file_suffix.size() ||
      file.compare(file.size() - file_suffix.size(), std::string::npos, file_suffix) != 0) {
    return testing::AssertionFailure() << "file '" << file << "' does not end with '" << file_suffix
                                       << "': " << error.what();
  }
  if (error.line() != line) {
    return testing::AssertionFailure() << "line " << error.line() << " != " << line << ": " << error.what();
  }
  if (error.reason().find(phrase) == std::string::npos) {
    return testing::AssertionFailure() << "reason lacks '" << phrase << "': " << error.what();
  }
  const std::string prefix = file + ":" + std::to_string(line) + ": ";
  if (std::string(error.what()).compare(0, prefix.size(), prefix) != 0) {
    return testing::AssertionFailure() << "what() does not start with '" << prefix << "': " << error.what();
  }
  return testing::AssertionSuccess();
}

}  // namespace test
}  // namespace swarm_coverage

/// Expects `statement` to throw a MapFormatError at FILE_SUFFIX:LINE whose reason contains PHRASE.
#define EXPECT_MAP_ERROR(statement, file_suffix, line, phrase)                                        \
  do {                                                                                                \
    try {                                                                                             \
      statement;                                                                                      \
      ADD_FAILURE() << "no MapFormatError from: " #statement;                                         \
    } catch (const swarm_coverage::MapFormatError& error_) {                                          \
      EXPECT_TRUE(swarm_coverage::test::isMapError(error_, file_suffix, line, phrase)) << #statement; \
    }                                                                                                 \
  } while (0)
