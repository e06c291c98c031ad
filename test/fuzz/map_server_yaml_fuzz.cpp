// libFuzzer target: parseMapServerYaml must return a map or throw MapFormatError, nothing else (scripts/fuzz).
#include <cstddef>
#include <cstdint>
#include <string>

#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/map_server_format.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  try {
    const swarm_coverage::MapServerMetadata m = swarm_coverage::parseMapServerYaml(input, "fuzz.yaml");
    if (!(m.resolution > 0) || m.image.empty() || !(m.free_thresh < m.occupied_thresh)) __builtin_trap();
  } catch (const swarm_coverage::MapFormatError&) {
  }
  return 0;
}
