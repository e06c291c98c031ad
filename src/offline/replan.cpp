#include "swarm_coverage/offline/replan.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "swarm_coverage/offline/vrp_greedy.h"

namespace swarm_coverage {

namespace {

constexpr long kNoInsertion = std::numeric_limits<long>::max();

/// The cheapest insertion of one vertex into one tour: its tentative tour length and position.
struct Insertion {
  long length = kNoInsertion;  ///< l_i^tent [moves]; kNoInsertion when v cannot be inserted
  std::size_t position = 0;    ///< v goes before tour[position] (position == size: appended)
};

void requireVertex(const NavigationGraph& graph, VertexId v, const std::string& what) {
  if (!graph.isVertex(v))
    throw std::invalid_argument("replanWalks: " + what + " " + std::to_string(v) + " is not a free vertex");
}

/// Smallest tentative length over the positions of `tour` (strict improvement in increasing position order).
Insertion bestInsertion(const Path& tour, long length, VertexId v, bool open, const ShortestPathSource& paths) {
  Insertion best;
  for (std::size_t p = 1; p < tour.size(); ++p) {
    const int da = paths.distance(tour[p - 1], v);
    const int db = paths.distance(v, tour[p]);
    if (da < 0 || db < 0) return best;  // v is in another component than this tour
    const long tentative = length - paths.distance(tour[p - 1], tour[p]) + da + db;
    if (tentative < best.length) best = Insertion{tentative, p};
  }
  if (open) {
    const int d = paths.distance(tour.back(), v);
    if (d >= 0 && length + d < best.length) best = Insertion{length + d, tour.size()};
  }
  return best;
}

}  // namespace

std::vector<Path> replanWalks(const NavigationGraph& graph, const ShortestPathSource& paths,
                              const std::vector<ReplanRobot>& robots, const std::vector<VertexId>& targets,
                              bool return_home) {
  if (robots.empty()) throw std::invalid_argument("replanWalks: no surviving robot");
  const bool open = !return_home;
  std::vector<Path> tours;
  std::vector<long> lengths;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    requireVertex(graph, robots[i].current, "current vertex");
    requireVertex(graph, robots[i].home, "home vertex");
    if (open) {
      tours.push_back({robots[i].current});
      lengths.push_back(0);
      continue;
    }
    const int d = paths.distance(robots[i].current, robots[i].home);
    if (d < 0)
      throw std::invalid_argument("replanWalks: robot " + std::to_string(i) + " cannot reach its home " +
                                  std::to_string(robots[i].home) + " from " + std::to_string(robots[i].current));
    tours.push_back({robots[i].current, robots[i].home});
    lengths.push_back(d);
  }

  std::vector<VertexId> todo;
  for (VertexId v : targets) {
    requireVertex(graph, v, "target");
    bool visited = false;  // where a robot is (or ends, returning home) needs no insertion
    for (const ReplanRobot& r : robots) visited = visited || v == r.current || (return_home && v == r.home);
    if (!visited) todo.push_back(v);
  }
  std::sort(todo.begin(), todo.end());
  todo.erase(std::unique(todo.begin(), todo.end()), todo.end());

  // best[i][k]: the cheapest insertion of todo[k] into tour i; only tour i's row changes when i grows.
  std::vector<std::vector<Insertion>> best(tours.size(), std::vector<Insertion>(todo.size()));
  for (std::size_t i = 0; i < tours.size(); ++i)
    for (std::size_t k = 0; k < todo.size(); ++k)
      best[i][k] = bestInsertion(tours[i], lengths[i], todo[k], open, paths);
  for (std::size_t k = 0; k < todo.size(); ++k) {
    bool reachable = false;
    for (std::size_t i = 0; i < tours.size(); ++i) reachable = reachable || best[i][k].length != kNoInsertion;
    if (!reachable)
      throw std::invalid_argument("replanWalks: no surviving robot can reach target " + std::to_string(todo[k]));
  }

  std::vector<bool> pending(todo.size(), true);
  for (std::size_t inserted = 0; inserted < todo.size(); ++inserted) {
    std::size_t chosen_k = 0;
    std::size_t chosen_i = 0;
    long chosen_length = kNoInsertion;
    for (std::size_t k = 0; k < todo.size(); ++k) {  // v increasing, then i increasing; strict improvement only
      if (!pending[k]) continue;
      for (std::size_t i = 0; i < tours.size(); ++i) {
        if (best[i][k].length < chosen_length) {
          chosen_length = best[i][k].length;
          chosen_k = k;
          chosen_i = i;
        }
      }
    }
    Path& tour = tours[chosen_i];
    tour.insert(tour.begin() + static_cast<std::ptrdiff_t>(best[chosen_i][chosen_k].position), todo[chosen_k]);
    lengths[chosen_i] = chosen_length;
    pending[chosen_k] = false;
    for (std::size_t k = 0; k < todo.size(); ++k)
      if (pending[k]) best[chosen_i][k] = bestInsertion(tour, lengths[chosen_i], todo[k], open, paths);
  }

  std::vector<Path> walks;
  walks.reserve(tours.size());
  for (const Path& tour : tours) walks.push_back(expandTour(tour, paths));
  return walks;
}

std::vector<VertexId> unvisitedVertices(const NavigationGraph& graph, const std::vector<Path>& flown) {
  std::vector<bool> seen(static_cast<std::size_t>(graph.map().cellCount()), false);
  for (const Path& path : flown) {
    for (VertexId v : path) {
      if (!graph.map().contains(v))
        throw std::out_of_range("unvisitedVertices: vertex " + std::to_string(v) + " is outside the grid");
      seen[static_cast<std::size_t>(v)] = true;
    }
  }
  std::vector<VertexId> unvisited;
  for (VertexId v : graph.vertices())
    if (!seen[static_cast<std::size_t>(v)]) unvisited.push_back(v);
  return unvisited;
}

}  // namespace swarm_coverage
