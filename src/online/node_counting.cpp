#include "swarm_coverage/online/node_counting.h"

namespace swarm_coverage {

VertexId NodeCounting::chooseNext(const CountMap& counts, VertexId current, TieBreaker& ties) const {
  return argminNeighbour(current, ties, [&counts](int, VertexId w) { return counts.visits(w); });
}

void NodeCounting::describeChange(const CountMap&, CountUpdate*) const {
  // visit_increment = 1 for `to` (set by decide) is the whole change.
}

}  // namespace swarm_coverage
