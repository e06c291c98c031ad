/// @file shared_maps.h
/// Where tests find the read-only Moving AI benchmark maps: ../shared/maps/movingai next to the repository
/// (see README.md "Tests" and maps/README.md). A missing map fails the calling test with a message naming the
/// file and every folder searched; it never skips.
#pragma once

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <string>
#include <vector>

namespace swarm_coverage {
namespace testing_support {

/// The folders searched, in order: $SWARM_COVERAGE_MOVINGAI_DIR (when set), <source>/../shared/maps/movingai,
/// /work/shared/maps/movingai (for a clone outside /work).
inline std::vector<std::string> movingAiCandidateDirs() {
  std::vector<std::string> dirs;
  const char* env = std::getenv("SWARM_COVERAGE_MOVINGAI_DIR");
  if (env != nullptr && *env != '\0') dirs.emplace_back(env);
  dirs.push_back(std::string(SWARM_COVERAGE_SOURCE_DIR) + "/../shared/maps/movingai");
  dirs.emplace_back("/work/shared/maps/movingai");
  return dirs;
}

/// The first candidate folder holding `name`, or "" (no failure recorded).
inline std::string findMovingAiDir(const std::string& name) {
  for (const std::string& dir : movingAiCandidateDirs()) {
    struct stat info;
    if (::stat((dir + "/" + name).c_str(), &info) == 0 && S_ISREG(info.st_mode)) return dir;
  }
  return std::string();
}

/// The failure text for a missing benchmark map `name`: which file, every path tried, and how to fix it.
inline std::string missingMovingAiMessage(const std::string& name) {
  std::string text = "Moving AI benchmark map " + name + " not found; looked for:";
  for (const std::string& dir : movingAiCandidateDirs()) text += "\n  " + dir + "/" + name;
  text +=
      "\nThese unit tests need the benchmark maps in ../shared/maps/movingai next to the repository "
      "(or set SWARM_COVERAGE_MOVINGAI_DIR to the folder holding them), see README.md \"Tests\".";
  return text;
}

/// The folder holding Berlin_1_256.map etc. Returns "" when none exists and then records a test failure
/// (ADD_FAILURE) with missingMovingAiMessage("Berlin_1_256.map").
inline std::string movingAiDir() {
  const std::string dir = findMovingAiDir("Berlin_1_256.map");
  if (dir.empty()) ADD_FAILURE() << missingMovingAiMessage("Berlin_1_256.map");
  return dir;
}

/// Path of one benchmark map, e.g. movingAiMap("Berlin_1_256.map"). Returns "" when that file is in no
/// candidate folder and then records a test failure (ADD_FAILURE) naming the file and the paths tried.
inline std::string movingAiMap(const std::string& name) {
  const std::string dir = findMovingAiDir(name);
  if (dir.empty()) {
    ADD_FAILURE() << missingMovingAiMessage(name);
    return std::string();
  }
  return dir + "/" + name;
}

}  // namespace testing_support
}  // namespace swarm_coverage
