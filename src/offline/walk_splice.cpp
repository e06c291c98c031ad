#include "swarm_coverage/offline/walk_splice.h"

#include <algorithm>
#include <unordered_map>

namespace swarm_coverage {
namespace {

/// Where a splice goes: after position `at` of the walk, the piece entered at its position `entry`.
struct Splice {
  enum Kind { kNone, kBackward, kForward, kDetour } kind = kNone;
  int at = -1;     ///< position in the walk after which the piece is inserted
  int entry = -1;  ///< position in the piece's cycle where it is entered
};

/// The positions 0..m-1 of a closed walk's cycle: m moves, or the one position of {v}.
int cycleSize(const Path& piece) { return piece.size() <= 1 ? static_cast<int>(piece.size()) : static_cast<int>(piece.size()) - 1; }

Splice findSplice(const NavigationGraph& graph, const Path& piece, const Path& walk) {
  // Positions of each walk vertex (its moves start there, except at the closing last entry).
  std::unordered_map<VertexId, std::vector<int>> positions;
  const int walk_positions = cycleSize(walk);
  for (int i = 0; i < walk_positions; ++i) positions[walk[i]].push_back(i);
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
        if (graph.adjacent(before, p_next)) return {Splice::kForward, (i + walk_positions - 1) % walk_positions, (j + 1) % m};
      }
    }
  }
  return detour;
}

}  // namespace

long spliceClosedWalk(const NavigationGraph& graph, const Path& piece, Path* walk) {
  if (piece.empty() || walk->empty()) return -1;
  const Splice splice = findSplice(graph, piece, *walk);
  if (splice.kind == Splice::kNone) return -1;
  const int m = cycleSize(piece);
  Path joined(walk->begin(), walk->begin() + splice.at + 1);
  switch (splice.kind) {
    case Splice::kBackward:  // piece from `entry` backwards round to entry + 1, then on along the walk
      for (int k = 0; k < m; ++k) joined.push_back(piece[(splice.entry - k + m) % m]);
      break;
    case Splice::kForward:  // piece from `entry` forwards round to entry - 1, then on along the walk
      for (int k = 0; k < m; ++k) joined.push_back(piece[(splice.entry + k) % m]);
      break;
    default:  // into the piece at `entry`, round it (m moves over m positions, or the one cell), back to the walk
      for (int k = 0; k <= pathLength(piece); ++k) joined.push_back(piece[(splice.entry + k) % m]);
      joined.push_back((*walk)[splice.at]);
      break;
  }
  joined.insert(joined.end(), walk->begin() + splice.at + 1, walk->end());
  const long added = static_cast<long>(pathLength(joined)) - pathLength(*walk) - pathLength(piece);
  *walk = std::move(joined);
  return added;
}

long joinClosedWalks(const NavigationGraph& graph, const std::vector<Path>& pieces, Path* walk) {
  std::vector<char> joined(pieces.size(), 0);
  long extra = 0;
  for (std::size_t done = 0; done < pieces.size(); ++done) {
    // A free splice first (a trial on a copy: cheap next to planning the pieces' tours), else any splice.
    int chosen = -1;
    Path best;
    long best_added = -1;
    for (std::size_t k = 0; k < pieces.size() && best_added != 0; ++k) {
      if (joined[k]) continue;
      Path trial = *walk;
      const long added = spliceClosedWalk(graph, pieces[k], &trial);
      if (added < 0 || (best_added >= 0 && added >= best_added)) continue;
      chosen = static_cast<int>(k);
      best_added = added;
      best = std::move(trial);
    }
    if (chosen < 0) return -1;
    joined[chosen] = 1;
    extra += best_added;
    *walk = std::move(best);
  }
  return extra;
}

}  // namespace swarm_coverage
