#include "swarm_coverage/online/edge_counting.h"

namespace swarm_coverage {

VertexId EdgeCounting::chooseNext(const CountMap& counts, VertexId current, TieBreaker& ties) const {
  const int base = edgeIndex().offset(current);
  return argminNeighbour(current, ties, [&counts, base](int i, VertexId) { return counts.edgeCount(base + i); });
}

void EdgeCounting::describeChange(const CountMap&, CountUpdate* update) const { update->edge_increment = 1; }

}  // namespace swarm_coverage
