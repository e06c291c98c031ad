// field_vehicle_model [--physics-hz HZ]: the emulated vehicle's dynamics for scripts/field_emulator, one request
// per stdin line, one reply per stdout line (protocol: emulated_airframe.h). Exit 0 at end of input, 2 on bad
// arguments.
#include <cstdlib>
#include <iostream>
#include <string>

#include "swarm_coverage/field/emulated_airframe.h"

int main(int argc, char** argv) {
  double physics_hz = 500.0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--physics-hz" && i + 1 < argc) {
      char* end = nullptr;
      physics_hz = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0' || !(physics_hz >= 50.0 && physics_hz <= 10000.0)) {
        std::cerr << "error: --physics-hz must be a number in [50, 10000], not '" << argv[i] << "'\n";
        return 2;
      }
    } else {
      std::cerr << "error: unknown argument '" << arg << "' (usage: field_vehicle_model [--physics-hz HZ])\n";
      return 2;
    }
  }
  swarm_coverage::EmulatedAirframe airframe(physics_hz);
  std::string line;
  while (std::getline(std::cin, line))
    std::cout << swarm_coverage::answerAirframeRequest(&airframe, line) << '\n' << std::flush;
  return 0;
}
