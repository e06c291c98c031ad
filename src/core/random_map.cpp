#include "swarm_coverage/core/random_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/core/seeded_random.h"

namespace swarm_coverage {

namespace {

constexpr int kRestarts = 1000;
constexpr int kMaxPasses = 16;

// The 8 neighbours in cyclic order N, NE, E, SE, S, SW, W, NW; the even positions are the 4-neighbours.
constexpr int kRingRow[8] = {-1, -1, 0, 1, 1, 1, 0, -1};
constexpr int kRingCol[8] = {0, 1, 1, 1, 0, -1, -1, -1};

bool onBorder(const GridMap& map, int row, int col) {
  return row == 0 || col == 0 || row == map.height() - 1 || col == map.width() - 1;
}

/// Incremental obstacle insertion keeping the invariants of one omega class (see generateRandomMap).
class ObstacleInserter {
 public:
  ObstacleInserter(int omega, int width, int height)
      : omega_(omega),
        map_(width, height),
        degree_(map_.cellCount()),
        dsu_(map_.cellCount(), -1),
        dsu_border_(map_.cellCount(), 0),
        free_count_(map_.cellCount()),
        visited_(map_.cellCount(), 0) {
    const NavigationGraph graph(map_);
    for (VertexId v = 0; v < map_.cellCount(); ++v) degree_[v] = graph.degree(v);
  }

  const GridMap& map() const { return map_; }
  int blockedCount() const { return map_.cellCount() - free_count_; }
  int minDegree() const {
    int best = 4;
    for (VertexId v = 0; v < map_.cellCount(); ++v) {
      if (map_.isFree(v)) best = std::min(best, degree_[v]);
    }
    return best;
  }
  int degree(VertexId v) const { return degree_[v]; }

  /// True when blocking free cell `c` keeps every invariant of the omega class.
  bool canBlock(VertexId c) {
    if (free_count_ - 1 < 2) return false;
    const int row = map_.rowOf(c);
    const int col = map_.colOf(c);
    const int min_degree = omega_ == 3 ? 1 : 2;
    for (int i = 0; i < 8; i += 2) {
      const int r = row + kRingRow[i];
      const int q = col + kRingCol[i];
      if (map_.contains(r, q) && !map_.isBlocked(r, q) && degree_[map_.idOf(r, q)] - 1 < min_degree) return false;
    }
    const int holes = holesAfterBlocking(c);
    if (omega_ == 1 ? holes != 0 : holes < 1) return false;
    return locallyConnected(row, col) || connectedWithout(c);
  }

  void block(VertexId c) {
    const int row = map_.rowOf(c);
    const int col = map_.colOf(c);
    hole_count_ = holesAfterBlocking(c);
    map_.setBlocked(c, true);
    --free_count_;
    dsu_[c] = c;
    dsu_border_[c] = onBorder(map_, row, col) ? 1 : 0;
    for (int i = 0; i < 8; i += 2) {
      const int r = row + kRingRow[i];
      const int q = col + kRingCol[i];
      if (map_.contains(r, q) && !map_.isBlocked(r, q)) --degree_[map_.idOf(r, q)];
    }
    for (int i = 0; i < 8; ++i) {
      const int r = row + kRingRow[i];
      const int q = col + kRingCol[i];
      if (map_.contains(r, q) && map_.isBlocked(r, q)) unite(c, map_.idOf(r, q));
    }
  }

 private:
  int find(int x) {
    while (dsu_[x] != x) {
      dsu_[x] = dsu_[dsu_[x]];
      x = dsu_[x];
    }
    return x;
  }

  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    dsu_[b] = a;
    dsu_border_[a] = dsu_border_[a] | dsu_border_[b];
  }

  /// Internal holes after blocking `c`: it merges the 8-components of its blocked 8-neighbours.
  int holesAfterBlocking(VertexId c) {
    const int row = map_.rowOf(c);
    const int col = map_.colOf(c);
    bool touches_border = onBorder(map_, row, col);
    int roots[8];
    int root_count = 0;
    int merged_holes = 0;
    for (int i = 0; i < 8; ++i) {
      const int r = row + kRingRow[i];
      const int q = col + kRingCol[i];
      if (!map_.contains(r, q) || !map_.isBlocked(r, q)) continue;
      const int root = find(map_.idOf(r, q));
      if (std::find(roots, roots + root_count, root) != roots + root_count) continue;
      roots[root_count++] = root;
      if (dsu_border_[root]) {
        touches_border = true;
      } else {
        ++merged_holes;
      }
    }
    return hole_count_ - merged_holes + (touches_border ? 0 : 1);
  }

  /// Sufficient local test: the free 4-neighbours of (row, col) are joined by free cells of its 8-ring.
  bool locallyConnected(int row, int col) const {
    bool free[8];
    int start = -1;
    int four_free = 0;
    for (int i = 0; i < 8; ++i) {
      const int r = row + kRingRow[i];
      const int q = col + kRingCol[i];
      free[i] = map_.contains(r, q) && !map_.isBlocked(r, q);
      if (!free[i]) start = i;
      if (free[i] && i % 2 == 0) ++four_free;
    }
    if (four_free <= 1 || start < 0) return true;
    int run = 0;
    int four_run = -1;
    for (int step = 1; step <= 8; ++step) {
      const int i = (start + step) % 8;
      if (!free[i]) continue;
      if (!free[(i + 7) % 8]) ++run;
      if (i % 2 == 0) {
        if (four_run >= 0 && four_run != run) return false;
        four_run = run;
      }
    }
    return true;
  }

  /// Exact test: the free 4-neighbours of `c` stay connected without `c` (then so does the whole free region,
  /// which is connected before). Breadth-first from one of them, stopping once all are reached.
  bool connectedWithout(VertexId c) {
    std::vector<VertexId> targets;
    for (int i = 0; i < 8; i += 2) {
      const int r = map_.rowOf(c) + kRingRow[i];
      const int q = map_.colOf(c) + kRingCol[i];
      if (map_.contains(r, q) && !map_.isBlocked(r, q)) targets.push_back(map_.idOf(r, q));
    }
    if (targets.size() <= 1) return true;
    ++visit_mark_;
    if (visit_mark_ == 0) {  // wrapped around: clear the marks
      std::fill(visited_.begin(), visited_.end(), 0);
      visit_mark_ = 1;
    }
    visited_[c] = visit_mark_;
    visited_[targets[0]] = visit_mark_;
    std::size_t found = 1;
    queue_.assign(1, targets[0]);
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const int row = map_.rowOf(queue_[head]);
      const int col = map_.colOf(queue_[head]);
      for (int i = 0; i < 8; i += 2) {
        const int r = row + kRingRow[i];
        const int q = col + kRingCol[i];
        if (!map_.contains(r, q)) continue;
        const VertexId n = map_.idOf(r, q);
        if (visited_[n] != visit_mark_ && map_.isFree(n)) {
          visited_[n] = visit_mark_;
          if (std::find(targets.begin(), targets.end(), n) != targets.end() && ++found == targets.size()) return true;
          queue_.push_back(n);
        }
      }
    }
    return false;
  }

  int omega_;
  GridMap map_;
  std::vector<int> degree_;               // free 4-neighbours of each free cell
  std::vector<int> dsu_;                  // union-find over blocked cells (8-connectivity), -1 for free cells
  std::vector<std::uint8_t> dsu_border_;  // per root: the component touches the map border
  int free_count_;
  int hole_count_ = 0;
  std::vector<std::uint32_t> visited_;  // BFS marks of connectedWithout (== visit_mark_: seen)
  std::uint32_t visit_mark_ = 0;
  std::vector<VertexId> queue_;
};

std::vector<VertexId> shuffledFreeCells(const GridMap& map, SeededRandom& rng) {
  std::vector<VertexId> cells;
  for (VertexId v = 0; v < map.cellCount(); ++v) {
    if (map.isFree(v)) cells.push_back(v);
  }
  rng.shuffle(cells.begin(), cells.end());
  return cells;
}

GridMap tryGenerate(int omega, int width, int height, int target, SeededRandom& rng) {
  ObstacleInserter inserter(omega, width, height);
  if (omega >= 2) {
    const int row = 1 + static_cast<int>(rng.below(static_cast<std::uint32_t>(height - 2)));
    const int col = 1 + static_cast<int>(rng.below(static_cast<std::uint32_t>(width - 2)));
    inserter.block(inserter.map().idOf(row, col));  // always allowed on a free grid of at least 4x4
  }
  for (int pass = 0; pass < kMaxPasses && inserter.blockedCount() < target; ++pass) {
    int accepted = 0;
    for (VertexId c : shuffledFreeCells(inserter.map(), rng)) {
      if (inserter.blockedCount() >= target) break;
      if (inserter.map().isFree(c) && inserter.canBlock(c)) {
        inserter.block(c);
        ++accepted;
      }
    }
    if (accepted == 0) break;
  }
  if (omega == 3 && inserter.minDegree() >= 2) {
    const GridMap& map = inserter.map();
    for (VertexId c : shuffledFreeCells(map, rng)) {
      bool makes_dead_end = false;
      for (int i = 0; i < 8; i += 2) {
        const int r = map.rowOf(c) + kRingRow[i];
        const int q = map.colOf(c) + kRingCol[i];
        if (map.contains(r, q) && !map.isBlocked(r, q) && inserter.degree(map.idOf(r, q)) == 2) makes_dead_end = true;
      }
      if (makes_dead_end && inserter.canBlock(c)) {
        inserter.block(c);
        break;
      }
    }
  }
  return inserter.map();
}

}  // namespace

int countInternalHoles(const GridMap& map) {
  std::vector<std::uint8_t> seen(map.cellCount(), 0);
  std::vector<VertexId> queue;
  int holes = 0;
  for (VertexId seed = 0; seed < map.cellCount(); ++seed) {
    if (seen[seed] || !map.isBlocked(seed)) continue;
    seen[seed] = 1;
    queue.assign(1, seed);
    bool touches_border = false;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int row = map.rowOf(queue[head]);
      const int col = map.colOf(queue[head]);
      touches_border = touches_border || onBorder(map, row, col);
      for (int i = 0; i < 8; ++i) {
        const int r = row + kRingRow[i];
        const int q = col + kRingCol[i];
        if (!map.contains(r, q)) continue;
        const VertexId n = map.idOf(r, q);
        if (!seen[n] && map.isBlocked(n)) {
          seen[n] = 1;
          queue.push_back(n);
        }
      }
    }
    if (!touches_border) ++holes;
  }
  return holes;
}

bool hasInternalHoles(const GridMap& map) { return countInternalHoles(map) > 0; }

int omegaOf(const GridMap& map) {
  const int free_cells = map.freeCount();
  if (free_cells == 0) return -1;
  const NavigationGraph graph(map);
  if (graph.components().count() != 1) return -1;
  if (free_cells == map.cellCount()) return 0;
  const bool holes = hasInternalHoles(map);
  const int delta = graph.minDegree();
  if (!holes && delta == 2) return 1;
  if (holes && delta == 2) return 2;
  if (holes && delta == 1) return 3;
  return -1;
}

GridMap generateRandomMap(int omega, int width, int height, std::uint64_t seed, double obstacle_fraction) {
  if (omega < 0 || omega > 3) {
    throw std::invalid_argument("generateRandomMap: omega must be 0, 1, 2 or 3, not " + std::to_string(omega));
  }
  if (width < 4 || height < 4) {
    throw std::invalid_argument("generateRandomMap: the map must be at least 4x4, not " + std::to_string(width) + "x" +
                                std::to_string(height));
  }
  if (!(obstacle_fraction >= 0.0 && obstacle_fraction < 1.0)) {
    throw std::invalid_argument("generateRandomMap: obstacle fraction must be in [0, 1)");
  }
  if (omega == 0) return GridMap(width, height);
  const GridMap probe(width, height);  // overflow check of width * height
  const int target = std::max(1, static_cast<int>(std::lround(obstacle_fraction * probe.cellCount())));
  SeededRandom rng(seed);
  for (int attempt = 0; attempt < kRestarts; ++attempt) {
    GridMap map = tryGenerate(omega, width, height, target, rng);
    if (omegaOf(map) == omega) return map;
  }
  throw std::runtime_error("generateRandomMap: no omega " + std::to_string(omega) + " map found in " +
                           std::to_string(kRestarts) + " attempts");
}

}  // namespace swarm_coverage
