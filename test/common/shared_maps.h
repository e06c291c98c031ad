/// @file shared_maps.h
/// Where tests find the read-only Moving AI benchmark maps (../shared/maps/movingai, see maps/README.md).
#pragma once

#include <cstdlib>
#include <string>
#include <sys/stat.h>

namespace swarm_coverage {
namespace testing_support {

/// The folder holding Berlin_1_256.map etc.: $SWARM_COVERAGE_MOVINGAI_DIR if set, else
/// <source>/../shared/maps/movingai, else /work/shared/maps/movingai (a clone outside /work). Returns ""
/// when none exists, so the calling test fails with a clear message instead of skipping.
inline std::string movingAiDir() {
  const char* env = std::getenv("SWARM_COVERAGE_MOVINGAI_DIR");
  const std::string candidates[] = {env != nullptr ? std::string(env) : std::string(),
                                    std::string(SWARM_COVERAGE_SOURCE_DIR) + "/../shared/maps/movingai",
                                    "/work/shared/maps/movingai"};
  for (const std::string& dir : candidates) {
    struct stat info;
    if (!dir.empty() && ::stat((dir + "/Berlin_1_256.map").c_str(), &info) == 0) return dir;
  }
  return std::string();
}

/// Path of one benchmark map, e.g. movingAiMap("Berlin_1_256.map"); "" when the folder is missing.
inline std::string movingAiMap(const std::string& name) {
  const std::string dir = movingAiDir();
  return dir.empty() ? std::string() : dir + "/" + name;
}

}  // namespace testing_support
}  // namespace swarm_coverage
