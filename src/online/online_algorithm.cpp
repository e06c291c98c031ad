#include "swarm_coverage/online/online_algorithm.h"

#include <stdexcept>
#include <string>

namespace swarm_coverage {

OnlineCoverageAlgorithm::OnlineCoverageAlgorithm(const NavigationGraph& graph)
    : graph_(graph), index_(std::make_shared<const EdgeIndex>(graph)) {
  if (graph.maxDegree() > kMaxOnlineDegree)
    throw std::invalid_argument("online coverage: vertex degree " + std::to_string(graph.maxDegree()) + " above " +
                                std::to_string(kMaxOnlineDegree));
}

bool OnlineCoverageAlgorithm::decide(const CountMap& counts, VertexId current, int robot, std::uint32_t seq,
                                     TieBreaker& ties, CountUpdate* update) const {
  if (!graph_.isVertex(current))
    throw std::invalid_argument("online coverage: robot position " + std::to_string(current) + " is not a vertex");
  if (index_->slots(current)[0] < 0) return false;
  CountUpdate u;
  u.robot = robot;
  u.seq = seq;
  u.from = current;
  u.to = chooseNext(counts, current, ties);
  u.visit_increment = 1;
  describeChange(counts, &u);
  *update = u;
  return true;
}

}  // namespace swarm_coverage
