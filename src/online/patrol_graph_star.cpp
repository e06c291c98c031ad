#include "swarm_coverage/online/patrol_graph_star.h"

#include <stdexcept>
#include <utility>

namespace swarm_coverage {

PatrolGraphStar::PatrolGraphStar(const NavigationGraph& graph)
    : OnlineCoverageAlgorithm(graph), p_(TransitionMatrix::uniform(graph)) {}

PatrolGraphStar::PatrolGraphStar(const NavigationGraph& graph, TransitionMatrix p)
    : OnlineCoverageAlgorithm(graph), p_(std::move(p)) {
  if (p_.edgeIndex() != edgeIndex())
    throw std::invalid_argument("PatrolGraphStar: the transition matrix belongs to another graph");
}

VertexId PatrolGraphStar::chooseNext(const CountMap& counts, VertexId current, TieBreaker& ties) const {
  const int base = edgeIndex().offset(current);
  const double departures = counts.departures(current) + 1.0;  // Algorithm 5 line 1, this departure included
  const TransitionMatrix& p = p_;
  return argminNeighbour(current, ties, [&counts, &p, base, departures](int i, VertexId) {
    return counts.edgeCount(base + i) / departures - p.probability(base + i);
  });
}

void PatrolGraphStar::describeChange(const CountMap&, CountUpdate* update) const {
  update->departure_increment = 1;
  update->edge_increment = 1;
}

}  // namespace swarm_coverage
