#include "swarm_coverage/offline/offline_plan.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace swarm_coverage {
namespace {

int checkedDistance(const ShortestPathSource& paths, VertexId from, VertexId to) {
  const int d = paths.distance(from, to);
  if (d < 0) {
    throw std::invalid_argument("tour vertices " + std::to_string(from) + " and " + std::to_string(to) +
                                " are not connected");
  }
  return d;
}

}  // namespace

void checkStarts(const NavigationGraph& graph, const std::vector<VertexId>& starts, const char* who) {
  if (starts.empty()) throw std::invalid_argument(std::string(who) + ": no robots");
  for (VertexId s : starts) {
    if (!graph.isVertex(s)) {
      throw std::invalid_argument(std::string(who) + ": start " + std::to_string(s) + " is not a free cell");
    }
  }
}

Path expandTour(const Path& tour, const ShortestPathSource& paths) {
  if (tour.empty()) throw std::invalid_argument("expandTour: empty tour");
  Path walk{tour.front()};
  for (std::size_t k = 1; k < tour.size(); ++k) {
    if (tour[k] == tour[k - 1]) continue;
    checkedDistance(paths, tour[k - 1], tour[k]);
    const Path piece = paths.shortestPath(tour[k - 1], tour[k]);
    walk.insert(walk.end(), piece.begin() + 1, piece.end());
  }
  return walk;
}

long tourLength(const Path& tour, const ShortestPathSource& paths) {
  long length = 0;
  for (std::size_t k = 1; k < tour.size(); ++k) length += checkedDistance(paths, tour[k - 1], tour[k]);
  return length;
}

long longestTourLength(const std::vector<Path>& tours, const ShortestPathSource& paths) {
  long longest = 0;
  for (const Path& tour : tours) longest = std::max(longest, tourLength(tour, paths));
  return longest;
}

}  // namespace swarm_coverage
