// field_map_info --map MAP [--robots N] [--starts TEXT]: prints the map frame the field bridge uses as one JSON
// object on stdout (map_frame.h). Exit 0 ok, 2 bad input ("error: ..." on stderr, nothing on stdout).
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

#include "swarm_coverage/field/map_frame.h"

int main(int argc, char** argv) {
  std::string map, starts;
  int robots = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--map" && has_value) {
      map = argv[++i];
    } else if (arg == "--starts" && has_value) {
      starts = argv[++i];
    } else if (arg == "--robots" && has_value) {
      char* end = nullptr;
      const long n = std::strtol(argv[++i], &end, 10);
      if (end == argv[i] || *end != '\0' || n < 1 || n > 1000) {
        std::cerr << "error: --robots must be an integer in [1, 1000], not '" << argv[i] << "'\n";
        return 2;
      }
      robots = static_cast<int>(n);
    } else {
      std::cerr << "error: unknown or incomplete argument '" << arg
                << "' (usage: field_map_info --map MAP [--robots N] [--starts TEXT])\n";
      return 2;
    }
  }
  if (map.empty()) {
    std::cerr << "error: --map is required\n";
    return 2;
  }
  try {
    std::cout << swarm_coverage::mapFrameJson(map, robots, starts) << '\n';
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
