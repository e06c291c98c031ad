/// @file sim_benchmark.cpp
/// Real-time factor of the Bullet multirotor simulator (issue 6): N vehicles fly shortest street paths between
/// random free cells of a city map, each through the §2.1 way-point planner, at distinct flight heights.
/// Prints sim time / wall time on one core.
///
/// Usage: sim_benchmark [--map FILE] [--vehicles N] [--sim-time S] [--cell-size M] [--rate HZ] [--seed K]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/sim/sim_world.h"
#include "swarm_coverage/sim/waypoint_planner.h"

using namespace swarm_coverage;

namespace {

// A 0/1 text grid. TODO: use core's loadMap() (map_io.h) once its implementation is merged.
GridMap readTextGrid(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<std::vector<int>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::vector<int> row;
    int cell;
    while (fields >> cell) row.push_back(cell);
    if (!row.empty()) rows.push_back(row);
  }
  if (rows.empty()) throw std::runtime_error(path + ": empty map");
  GridMap map(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()));
  for (int r = 0; r < map.height(); ++r) {
    if (static_cast<int>(rows[r].size()) != map.width()) throw std::runtime_error(path + ": ragged rows");
    for (int c = 0; c < map.width(); ++c) map.setBlocked(r, c, rows[r][c] != 0);
  }
  return map;
}

// Breadth-first shortest path from `from` to `to` (both vertices), excluding `from`.
std::deque<VertexId> shortestPath(const NavigationGraph& graph, VertexId from, VertexId to) {
  std::vector<VertexId> parent(graph.cellCount(), -1);
  std::deque<VertexId> queue{from};
  parent[from] = from;
  while (!queue.empty() && parent[to] < 0) {
    const VertexId u = queue.front();
    queue.pop_front();
    for (VertexId v : graph.neighbours(u)) {
      if (parent[v] < 0) {
        parent[v] = u;
        queue.push_back(v);
      }
    }
  }
  std::deque<VertexId> path;
  if (parent[to] < 0) return path;
  for (VertexId v = to; v != from; v = parent[v]) path.push_front(v);
  return path;
}

}  // namespace

int main(int argc, char** argv) {
  std::string map_path = "maps/city_20x20.txt";
  int vehicles = 10;
  double sim_time = 120.0;
  double cell_size = 4.0;
  double rate = 1000.0;
  unsigned seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const char* value = argv[i + 1];
    if (key == "--map")
      map_path = value;
    else if (key == "--vehicles")
      vehicles = std::atoi(value);
    else if (key == "--sim-time")
      sim_time = std::atof(value);
    else if (key == "--cell-size")
      cell_size = std::atof(value);
    else if (key == "--rate")
      rate = std::atof(value);
    else if (key == "--seed")
      seed = static_cast<unsigned>(std::atoi(value));
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      return 2;
    }
  }
  try {
    GridMap map = readTextGrid(map_path);
    map.setCellSize(cell_size);
    const NavigationGraph graph(map);
    const std::vector<VertexId>& free_cells = graph.vertices();
    if (static_cast<int>(free_cells.size()) < vehicles) throw std::runtime_error("more vehicles than free cells");

    SimWorldParams params;
    params.physics_rate = rate;
    params.building_height = 30.0;
    params.seed = seed;
    SimWorld world(map, params);
    std::mt19937 rng(seed);
    std::vector<VertexId> shuffled = free_cells;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);

    std::vector<WaypointPlanner> planners;
    std::vector<std::deque<VertexId>> routes(vehicles);
    std::vector<VertexId> at(vehicles);
    for (int i = 0; i < vehicles; ++i) {
      planners.emplace_back(map, 2.0 + 0.6 * i);  // distinct flight heights: no vehicle-vehicle conflicts
      at[i] = shuffled[i];
      const Eigen::Vector3d p = planners[i].vertexPosition(at[i]);
      world.addVehicle(p.x(), p.y(), p.z());
    }
    std::uniform_int_distribution<int> pick(0, static_cast<int>(free_cells.size()) - 1);
    long vertices_reached = 0;
    const double control_period = 0.02;  // the planner runs at 50 Hz, like a coverage node
    const auto start = std::chrono::steady_clock::now();
    while (world.time() < sim_time) {
      for (int i = 0; i < vehicles; ++i) {
        const Eigen::Vector3d position = world.vehicleState(i).position;
        WaypointPlanner& planner = planners[i];
        if (!planner.hasTarget() || planner.update(position)) {
          if (planner.hasTarget()) {
            at[i] = planner.targetVertex();
            ++vertices_reached;
          }
          while (routes[i].empty()) routes[i] = shortestPath(graph, at[i], free_cells[pick(rng)]);
          planner.setTargetVertex(routes[i].front(), position);
          routes[i].pop_front();
        }
        world.setTarget(i, planner.command());
      }
      world.step(control_period);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("map %s (%dx%d, cell %.1f m, %d buildings), %d vehicles, physics %.0f Hz\n", map_path.c_str(),
                map.width(), map.height(), cell_size, world.buildingCount(), vehicles, rate);
    std::printf("sim_time_s %.2f wall_time_s %.3f real_time_factor %.1f vertices_reached %ld collisions %d\n",
                world.time(), wall, world.time() / wall, vertices_reached, world.crashedCount());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
