#include "swarm_coverage/offline/walk_splice.h"

#include <unordered_map>

namespace swarm_coverage {
namespace {

/// Where a splice goes: after position `at` of the walk, the piece entered at its position `entry`.
struct Splice {
  enum Kind { kNone, kBackward, kForward, kDetour } kind = kNone;
  int at = -1;     ///< position in the walk after which the piece is inserted
  int entry = -1;  ///< position in the piece's cycle where it is entered
  long added() const { return kind == kDetour ? 2 : 0; }
};

/// The positions 0..m-1 of a closed walk's cycle: m moves, or the one position of {v}.
int cycleSize(const Path& walk) {
  return walk.size() <= 1 ? static_cast<int>(walk.size()) : static_cast<int>(walk.size()) - 1;
}

/// The positions of each vertex of a closed walk's cycle (where its moves start).
using WalkPositions = std::unordered_map<VertexId, std::vector<int>>;

WalkPositions positionsOf(const Path& walk) {
  WalkPositions positions;
  for (int i = 0; i < cycleSize(walk); ++i) positions[walk[i]].push_back(i);
  return positions;
}

/// The first free splice of `piece` into `walk` (scanning the piece's positions in order), else the first
/// detour, else none.
Splice findSplice(const NavigationGraph& graph, const Path& piece, const Path& walk, const WalkPositions& positions) {
  const int walk_positions = cycleSize(walk);
  const int m = cycleSize(piece);
  Splice detour;
  for (int j = 0; j < m; ++j) {
    const VertexId p = piece[j];
    const VertexId p_next = piece[(j + 1) % m];
    for (VertexId a : graph.neighbours(p)) {
      const auto found = positions.find(a);
      if (found == positions.end()) continue;
      for (int i : found->second) {
        if (detour.kind == Splice::kNone) detour = {Splice::kDetour, i, j};
        if (m < 2 || walk_positions < 2) continue;
        // The walk's move i -> i+1 beside the piece's move j+1 -> j, or its move i-1 -> i beside j -> j+1.
        const VertexId after = walk[(i + 1) % walk_positions];
        const VertexId before = walk[(i + walk_positions - 1) % walk_positions];
        if (graph.adjacent(after, p_next)) return {Splice::kBackward, i, j};
        if (graph.adjacent(before, p_next)) {
          return {Splice::kForward, (i + walk_positions - 1) % walk_positions, (j + 1) % m};
        }
      }
    }
  }
  return detour;
}

/// `walk` with `piece` inserted where `splice` says.
Path applySplice(const Path& piece, const Path& walk, const Splice& splice) {
  const int m = cycleSize(piece);
  Path joined(walk.begin(), walk.begin() + splice.at + 1);
  joined.reserve(walk.size() + piece.size() + 2);
  switch (splice.kind) {
    case Splice::kBackward:  // piece from `entry` backwards round to entry + 1, then on along the walk
      for (int k = 0; k < m; ++k) joined.push_back(piece[(splice.entry - k + m) % m]);
      break;
    case Splice::kForward:  // piece from `entry` forwards round to entry - 1, then on along the walk
      for (int k = 0; k < m; ++k) joined.push_back(piece[(splice.entry + k) % m]);
      break;
    default:  // into the piece at `entry`, round it (m moves over m positions, or the one cell), back to the walk
      for (int k = 0; k <= pathLength(piece); ++k) joined.push_back(piece[(splice.entry + k) % m]);
      joined.push_back(walk[splice.at]);
      break;
  }
  joined.insert(joined.end(), walk.begin() + splice.at + 1, walk.end());
  return joined;
}

}  // namespace

long spliceClosedWalk(const NavigationGraph& graph, const Path& piece, Path* walk) {
  if (piece.empty() || walk->empty()) return -1;
  const Splice splice = findSplice(graph, piece, *walk, positionsOf(*walk));
  if (splice.kind == Splice::kNone) return -1;
  *walk = applySplice(piece, *walk, splice);
  return splice.added();
}

long joinClosedWalks(const NavigationGraph& graph, const std::vector<Path>& pieces, Path* walk) {
  std::vector<char> joined(pieces.size(), 0);
  std::size_t left = 0;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    joined[k] = pieces[k].empty() ? 1 : 0;  // nothing to join
    left += joined[k] ? 0 : 1;
  }
  long extra = 0;
  for (; left > 0; --left) {
    const WalkPositions positions = positionsOf(*walk);
    int chosen = -1;
    Splice best;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      if (joined[k]) continue;
      const Splice splice = findSplice(graph, pieces[k], *walk, positions);
      if (splice.kind == Splice::kNone || (chosen >= 0 && splice.added() >= best.added())) continue;
      chosen = static_cast<int>(k);
      best = splice;
      if (best.added() == 0) break;
    }
    if (chosen < 0) return -1;
    joined[chosen] = 1;
    extra += best.added();
    *walk = applySplice(pieces[chosen], *walk, best);
  }
  return extra;
}

}  // namespace swarm_coverage
