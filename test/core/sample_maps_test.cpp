// The sample maps in maps/ written by scripts/generate-maps: each has the properties its name promises and
// is exactly what the generator gives for the script's arguments (so the script reproduces them).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/random_map.h"

namespace swarm_coverage {
namespace {

/// The seed scripts/generate-maps passes for the omega maps.
constexpr std::uint64_t kSampleMapSeed = 32;

std::string mapPath(const std::string& name) { return std::string(SWARM_COVERAGE_SOURCE_DIR) + "/maps/" + name; }

TEST(SampleMaps, OmegaMapsMatchTheirNameAndTheGenerator) {
  for (int omega = 0; omega <= 3; ++omega) {
    for (int size : {4, 6, 8}) {
      const std::string name =
          "omega" + std::to_string(omega) + "_" + std::to_string(size) + "x" + std::to_string(size) + ".txt";
      SCOPED_TRACE(name);
      const GridMap map = loadMap(mapPath(name));
      EXPECT_EQ(map.width(), size);
      EXPECT_EQ(map.height(), size);
      EXPECT_EQ(omegaOf(map), omega);
      EXPECT_EQ(map, generateRandomMap(omega, size, size, kSampleMapSeed));
    }
  }
}

TEST(SampleMaps, FreeGridsAreObstacleFree) {
  for (int size : {5, 10, 15, 40}) {
    const std::string name = "free_" + std::to_string(size) + "x" + std::to_string(size) + ".txt";
    SCOPED_TRACE(name);
    EXPECT_EQ(loadMap(mapPath(name)), GridMap(size, size));
  }
}

}  // namespace
}  // namespace swarm_coverage
