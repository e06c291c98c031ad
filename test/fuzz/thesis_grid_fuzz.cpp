// libFuzzer target: parseThesisGrid must return a map or throw MapFormatError, nothing else (scripts/fuzz).
#include <cstddef>
#include <cstdint>
#include <string>

#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/thesis_grid_format.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  try {
    const swarm_coverage::GridMap map = swarm_coverage::parseThesisGrid(input, "fuzz.txt");
    if (map.cellCount() <= 0) __builtin_trap();
  } catch (const swarm_coverage::MapFormatError&) {
  }
  return 0;
}
