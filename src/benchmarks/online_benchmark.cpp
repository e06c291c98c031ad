// Throughput of the online swarm simulator in robot-steps per second (issue 3, "Speed").
// Usage: online_benchmark [--map MAP] [--robots N] [--algorithm nc|lrta|ec|pg] [--steps S] [--min-visits C]
//                     [--seed S] [--per-robot-copies] [--repeat K]
// Robots start at distinct random vertices of the largest connected component (the rest of the map is
// blocked, as `--allow-unreachable` does); the run lasts S synchronous steps, or ends earlier if coverage with
// C visits completes (the default C is so large that it does not). --repeat K runs K times with seeds
// S..S+K-1 (new starts each time) and reports the total, e.g. K complete single coverages with --min-visits 1.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/seeded_random.h"
#include "swarm_coverage/online/online_algorithm_factory.h"
#include "swarm_coverage/online/swarm_simulator.h"

using namespace swarm_coverage;

int main(int argc, char** argv) {
  std::string map_path = "/work/shared/maps/movingai/Berlin_1_256.map";
  std::string algorithm_name = "nc";
  int robots = 50;
  long long steps = 200000;
  int min_visits = 1 << 30;
  std::uint64_t seed = 1;
  bool per_robot = false;
  int repeat = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "error: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--map")
      map_path = next();
    else if (a == "--robots")
      robots = std::atoi(next().c_str());
    else if (a == "--algorithm")
      algorithm_name = next();
    else if (a == "--steps")
      steps = std::atoll(next().c_str());
    else if (a == "--min-visits")
      min_visits = std::atoi(next().c_str());
    else if (a == "--seed")
      seed = std::strtoull(next().c_str(), nullptr, 10);
    else if (a == "--per-robot-copies")
      per_robot = true;
    else if (a == "--repeat")
      repeat = std::atoi(next().c_str());
    else {
      std::cerr << "usage: online_benchmark [--map MAP] [--robots N] [--algorithm nc|lrta|ec|pg] [--steps S]"
                   " [--min-visits C] [--seed S] [--per-robot-copies] [--repeat K]\n";
      return 2;
    }
  }
  try {
    const NavigationGraph full(loadMap(map_path));
    const Components comp = full.components();
    int largest = 0;
    for (int c = 1; c < comp.count(); ++c)
      if (comp.size[c] > comp.size[largest]) largest = c;
    VertexId anchor = -1;
    for (VertexId v : full.vertices())
      if (comp.label[v] == largest) {
        anchor = v;
        break;
      }
    const NavigationGraph graph(blockUnreachable(full, {anchor}));
    const auto algorithm = makeOnlineAlgorithm(algorithm_name, graph);
    long long moves = 0, total_steps = 0;
    int completed = 0;
    double seconds = 0.0;
    for (int run = 0; run < repeat; ++run) {
      SeededRandom random(seed + run);
      std::vector<VertexId> starts;
      for (int r = 0; r < robots; ++r)
        starts.push_back(graph.vertices()[random.below(static_cast<std::uint32_t>(graph.vertexCount()))]);
      SimulationOptions options;
      options.max_steps = steps;
      options.min_visits = min_visits;
      options.seed = seed + run;
      options.shared_view = !per_robot;
      const auto t0 = std::chrono::steady_clock::now();
      const SimulationResult result = simulateSwarm(*algorithm, starts, options);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      moves += result.moves;
      total_steps += result.steps;
      completed += result.complete;
    }
    std::printf(
        "map %s (%d reachable vertices), %d robots, %s, %s, %d run(s): %lld robot-steps in %.3f s = %.2f "
        "million robot-steps/s (%d complete, %lld steps)\n",
        map_path.c_str(), graph.vertexCount(), robots, algorithm_name.c_str(),
        per_robot ? "per-robot copies" : "shared view", repeat, moves, seconds, moves / seconds / 1e6, completed,
        total_steps);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
