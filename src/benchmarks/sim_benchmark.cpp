/// @file sim_benchmark.cpp
/// Real-time factor of the Bullet multirotor simulator (issue 6): N vehicles fly shortest street paths between
/// random free cells of a city map, each through the §2.1 way-point planner, at distinct flight heights.
/// Prints sim time / wall time (the real-time factor; single-threaded), and sim time / CPU time, which a busy
/// machine disturbs less.
///
/// Usage: sim_benchmark [--map FILE] [--vehicles N] [--sim-time S] [--cell-size M] [--rate HZ] [--seed K]
///                      [--gains FILE]   (defaults: maps/city_20x20.txt, 10, 120, 4, 1000, 1, built-in gains)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarm_coverage/core/bfs_distances.h"
#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/core/seeded_random.h"
#include "swarm_coverage/sim/controller_gains.h"
#include "swarm_coverage/sim/sim_world.h"
#include "swarm_coverage/sim/waypoint_planner.h"

using namespace swarm_coverage;

int main(int argc, char** argv) {
  std::string map_path = "maps/city_20x20.txt";
  int vehicles = 10;
  double sim_time = 120.0;
  double cell_size = 4.0;
  double rate = 1000.0;
  unsigned seed = 1;
  std::string gains_path;
  const char* const usage =
      "usage: sim_benchmark [--map FILE] [--vehicles N] [--sim-time S] [--cell-size M] [--rate HZ] [--seed K]"
      " [--gains FILE]\n";
  try {
    for (int i = 1; i < argc; i += 2) {
      const std::string key = argv[i];
      if (key == "--help" || key == "-h") {
        std::printf("%s", usage);
        return 0;
      }
      if (i + 1 >= argc) throw std::invalid_argument(key + " needs a value");
      const std::string value = argv[i + 1];
      if (key == "--map") {
        map_path = value;
      } else if (key == "--vehicles") {
        vehicles = std::stoi(value);
      } else if (key == "--sim-time") {
        sim_time = std::stod(value);
      } else if (key == "--cell-size") {
        cell_size = std::stod(value);
      } else if (key == "--rate") {
        rate = std::stod(value);
      } else if (key == "--seed") {
        seed = static_cast<unsigned>(std::stoul(value));
      } else if (key == "--gains") {
        gains_path = value;
      } else {
        throw std::invalid_argument("unknown option " + key);
      }
    }
    if (vehicles < 1 || !(sim_time > 0.0)) throw std::invalid_argument("need --vehicles >= 1 and --sim-time > 0");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n%s", e.what(), usage);
    return 2;
  }
  try {
    GridMap map = loadMap(map_path);
    map.setCellSize(cell_size);
    const NavigationGraph graph(map);
    // Fly within the largest street network (a closed courtyard would be unreachable).
    const Components components = graph.components();
    const int largest =
        static_cast<int>(std::max_element(components.size.begin(), components.size.end()) - components.size.begin());
    std::vector<VertexId> free_cells;
    for (VertexId v : graph.vertices()) {
      if (components.label[v] == largest) free_cells.push_back(v);
    }
    if (static_cast<int>(free_cells.size()) < vehicles) throw std::runtime_error("more vehicles than free cells");

    SimWorldParams params;
    params.physics_rate = rate;
    params.building_height = 30.0;
    params.seed = seed;
    if (!gains_path.empty()) params.gains = loadControllerGains(gains_path);
    SimWorld world(map, params);
    SeededRandom rng(seed);
    std::vector<VertexId> shuffled = free_cells;
    rng.shuffle(shuffled.begin(), shuffled.end());

    std::vector<WaypointPlanner> planners;
    std::vector<std::vector<VertexId>> routes(vehicles);  // the rest of each route, next vertex last
    std::vector<VertexId> at(vehicles);
    for (int i = 0; i < vehicles; ++i) {
      planners.emplace_back(map, 2.0 + 0.6 * i);  // distinct flight heights: no vehicle-vehicle conflicts
      at[i] = shuffled[i];
      const Eigen::Vector3d p = planners[i].vertexPosition(at[i]);
      world.addVehicle(p.x(), p.y(), p.z());
    }
    long vertices_reached = 0;
    const double control_period = 0.02;  // the planner runs at 50 Hz, like a coverage node
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    while (world.time() < sim_time) {
      for (int i = 0; i < vehicles; ++i) {
        const Eigen::Vector3d position = world.vehicleState(i).position;
        WaypointPlanner& planner = planners[i];
        if (!planner.hasTarget() || planner.update(position)) {
          if (planner.hasTarget()) {
            at[i] = planner.targetVertex();
            ++vertices_reached;
          }
          while (routes[i].empty()) {
            routes[i] =
                bfsTree(graph, at[i]).pathTo(free_cells[rng.below(static_cast<std::uint32_t>(free_cells.size()))]);
            std::reverse(routes[i].begin(), routes[i].end());
            if (!routes[i].empty()) routes[i].pop_back();  // the vertex it is on
          }
          planner.setTargetVertex(routes[i].back(), position);
          routes[i].pop_back();
        }
        world.setTarget(i, planner.command());
      }
      world.step(control_period);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    std::printf("map %s (%dx%d, cell %.1f m, %d buildings), %d vehicles, physics %.0f Hz\n", map_path.c_str(),
                map.width(), map.height(), cell_size, world.buildingCount(), vehicles, rate);
    std::printf("sim_time_s %.2f wall_time_s %.3f real_time_factor %.1f cpu_time_s %.3f cpu_real_time_factor %.1f\n",
                world.time(), wall, world.time() / wall, cpu, world.time() / cpu);
    std::printf("vertices_reached %ld collisions %d\n", vertices_reached, world.crashedCount());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
