// libFuzzer target: parsePng (then mapFromImage) must return a map or throw MapFormatError, nothing else
// (scripts/fuzz).
#include <cstddef>
#include <cstdint>
#include <string>

#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/map_server_format.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  try {
    const swarm_coverage::GrayImage image = swarm_coverage::parsePng(input, "fuzz.png");
    if (image.pixels.size() != static_cast<std::size_t>(image.width) * image.height) __builtin_trap();
    swarm_coverage::MapServerMetadata metadata;
    metadata.resolution = 0.05;
    const swarm_coverage::GridMap map = swarm_coverage::mapFromImage(image, metadata);
    if (map.width() != image.width || map.height() != image.height) __builtin_trap();
  } catch (const swarm_coverage::MapFormatError&) {
  }
  return 0;
}
