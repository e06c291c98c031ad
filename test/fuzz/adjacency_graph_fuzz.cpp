// libFuzzer target: parseAdjacencyGraph (input = ADJ '\0' POS) must return a map or throw MapFormatError, nothing else
// (scripts/fuzz).
#include <cstddef>
#include <cstdint>
#include <string>

#include "swarm_coverage/core/adjacency_graph_format.h"
#include "swarm_coverage/core/map_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  try {
    // The .adj text, a NUL byte, the .pos text (no NUL: an empty .pos).
    const std::size_t nul = input.find('\0');
    const std::string adjacency = input.substr(0, nul);
    const std::string positions = nul == std::string::npos ? std::string() : input.substr(nul + 1);
    const swarm_coverage::GridMap map =
        swarm_coverage::parseAdjacencyGraph(adjacency, positions, "fuzz.adj", "fuzz.pos");
    if (map.freeCount() <= 0) __builtin_trap();
  } catch (const swarm_coverage::MapFormatError&) {
  }
  return 0;
}
