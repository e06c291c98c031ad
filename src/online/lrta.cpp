#include "swarm_coverage/online/lrta.h"

namespace swarm_coverage {

VertexId Lrta::chooseNext(const CountMap& counts, VertexId current, TieBreaker& ties) const {
  return argminNeighbour(current, ties, [&counts](int, VertexId w) { return counts.lrta(w); });
}

void Lrta::describeChange(const CountMap& counts, CountUpdate* update) const {
  const int value = 1 + counts.lrta(update->to);
  update->lrta_value = value > counts.lrta(update->from) ? value : counts.lrta(update->from);
}

}  // namespace swarm_coverage
