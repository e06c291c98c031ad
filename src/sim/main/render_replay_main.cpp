// render_replay --map MAP --poses POSE_LOG --out DIR [--building-height M] [--size PX]: the end-of-run pictures
// (top view, perspective view, heat map) of a recorded run, drawn by SceneRenderer from its poses (a pose log,
// flight_recorder.h; scripts/replay writes it from a rosbag). Prints the paths written, one a line.
// Exit 0 ok, 2 bad input ("error: ..." naming the file or option on stderr, no picture written), 1 render failure.
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

#include "swarm_coverage/core/atomic_file.h"
#include "swarm_coverage/core/file_format_error.h"
#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/sim/flight_recorder.h"
#include "swarm_coverage/sim/scene_renderer.h"

namespace {

constexpr const char* kUsage =
    "usage: render_replay --map MAP --poses POSE_LOG --out DIR [--building-height M] [--size PX]";

bool parseNumber(const std::string& option, const char* text, double low, double high, double* value) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(v >= low && v <= high)) {
    std::cerr << "error: " << option << " must be a number in [" << low << ", " << high << "], not '" << text
              << "'\n";
    return false;
  }
  *value = v;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string map_path, poses, out;
  double building_height = 10.0, size = 800.0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--map" && has_value) {
      map_path = argv[++i];
    } else if (arg == "--poses" && has_value) {
      poses = argv[++i];
    } else if (arg == "--out" && has_value) {
      out = argv[++i];
    } else if (arg == "--building-height" && has_value) {
      if (!parseNumber(arg, argv[++i], 0.01, 1000.0, &building_height)) return 2;
    } else if (arg == "--size" && has_value) {
      if (!parseNumber(arg, argv[++i], 16, 4096, &size)) return 2;
    } else {
      std::cerr << "error: unknown or incomplete argument '" << arg << "' (" << kUsage << ")\n";
      return 2;
    }
  }
  if (map_path.empty() || poses.empty() || out.empty()) {
    std::cerr << "error: --map, --poses and --out are required (" << kUsage << ")\n";
    return 2;
  }
  try {
    const swarm_coverage::GridMap map = swarm_coverage::loadMap(map_path);
    const swarm_coverage::FlightRecorder flights = swarm_coverage::replayPoseLog(map, poses);
    if (flights.vehicleCount() == 0) {
      std::cerr << "error: " << poses << ": no pose to draw\n";
      return 2;
    }
    swarm_coverage::RenderOptions options;
    options.width = options.height = static_cast<int>(size);
    swarm_coverage::SceneRenderer renderer(map, building_height, options);
    for (const std::string& path : renderer.writeImages(flights.sceneState(), out)) std::cout << path << '\n';
  } catch (const swarm_coverage::RenderError& e) {
    std::cerr << "error: rendering failed: " << e.what() << '\n';
    return 1;
  } catch (const std::exception& e) {  // FileFormatError, MapFormatError, FileWriteError, std::invalid_argument
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
