#include "swarm_coverage/offline/rectangle_tour.h"

#include <algorithm>
#include <deque>
#include <stdexcept>
#include <utility>
#include <vector>

namespace swarm_coverage {
namespace {

/// A closed walk (first cell not repeated at the end) over an h x w grid of (row, col) cells, h even, w >= 2:
/// row 0 left to right, then rows 1..h-1 alternately over columns w-1..1 and 1..w-1, then up column 0.
std::vector<std::pair<int, int>> evenCycle(int h, int w) {
  std::vector<std::pair<int, int>> cells;
  for (int j = 0; j < w; ++j) cells.emplace_back(0, j);
  for (int i = 1; i < h; ++i) {
    for (int k = 1; k < w; ++k) cells.emplace_back(i, i % 2 == 1 ? w - k : k);
  }
  for (int i = h - 1; i >= 1; --i) cells.emplace_back(i, 0);
  return cells;
}

/// h and w odd, both >= 3: evenCycle(h - 1, w), whose row h-2 runs from column w-1 down to 0, with the last
/// row added as detours: after (h-2, w-1) down and back up; between (h-2, c+1) and (h-2, c) for even c down,
/// across and up. |V| + 1 moves.
std::vector<std::pair<int, int>> oddWalk(int h, int w) {
  const std::vector<std::pair<int, int>> top = evenCycle(h - 1, w);
  std::vector<std::pair<int, int>> cells;
  const int row = h - 2;
  for (std::size_t k = 0; k < top.size(); ++k) {
    cells.push_back(top[k]);
    if (top[k].first != row) continue;
    const int c = top[k].second;
    if (c == w - 1) {
      cells.emplace_back(h - 1, w - 1);
      cells.emplace_back(row, w - 1);
    } else if (c % 2 == 1 && k + 1 < top.size() && top[k + 1] == std::make_pair(row, c - 1)) {
      cells.emplace_back(h - 1, c);
      cells.emplace_back(h - 1, c - 1);
    }
  }
  return cells;
}

}  // namespace

bool rectangleCoverageWalk(const NavigationGraph& graph, VertexId start, Path* walk) {
  if (!graph.isVertex(start)) throw std::invalid_argument("rectangleCoverageWalk: the start is not a free cell");
  const GridMap& map = graph.map();
  // The component of the start and its bounding box.
  std::vector<char> seen(graph.cellCount(), 0);
  std::deque<VertexId> queue{start};
  seen[start] = 1;
  long count = 0;
  int r0 = map.rowOf(start), r1 = r0, c0 = map.colOf(start), c1 = c0;
  while (!queue.empty()) {
    const VertexId v = queue.front();
    queue.pop_front();
    ++count;
    r0 = std::min(r0, map.rowOf(v));
    r1 = std::max(r1, map.rowOf(v));
    c0 = std::min(c0, map.colOf(v));
    c1 = std::max(c1, map.colOf(v));
    for (VertexId w : graph.neighbours(v)) {
      if (!seen[w]) {
        seen[w] = 1;
        queue.push_back(w);
      }
    }
  }
  const int rows = r1 - r0 + 1;
  const int cols = c1 - c0 + 1;
  if (rows < 2 || cols < 2 || count != static_cast<long>(rows) * cols) return false;
  // (i, j) of the construction -> a cell: transposed when only the columns are even in number.
  const bool transpose = rows % 2 == 1 && cols % 2 == 0;
  const int h = transpose ? cols : rows;
  const int w = transpose ? rows : cols;
  const std::vector<std::pair<int, int>> cells = h % 2 == 0 ? evenCycle(h, w) : oddWalk(h, w);
  Path cycle;
  cycle.reserve(cells.size());
  for (const auto& cell : cells) {
    cycle.push_back(transpose ? map.idOf(r0 + cell.second, c0 + cell.first)
                              : map.idOf(r0 + cell.first, c0 + cell.second));
  }
  // Rotate the closed walk to begin (and end) at the start.
  const auto at = std::find(cycle.begin(), cycle.end(), start);
  std::rotate(cycle.begin(), at, cycle.end());
  cycle.push_back(start);
  *walk = std::move(cycle);
  return true;
}

}  // namespace swarm_coverage
