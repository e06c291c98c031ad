#include "swarm_coverage/online/coverage_agent.h"

#include <stdexcept>
#include <string>

namespace swarm_coverage {

CoverageAgent::CoverageAgent(const OnlineCoverageAlgorithm& algorithm, int robot, int robot_count, std::uint64_t seed)
    : algorithm_(algorithm),
      robot_(robot),
      seed_(seed),
      ties_(seed),
      counts_(algorithm.makeCountMap()),
      filter_(robot_count) {
  if (robot < 0 || robot >= robot_count)
    throw std::invalid_argument("CoverageAgent: robot id " + std::to_string(robot) + " outside 0.." +
                                std::to_string(robot_count - 1));
}

void CoverageAgent::reset(const std::vector<VertexId>& starts) {
  counts_ = algorithm_.makeCountMap();
  filter_ = UpdateFilter(filter_.robotCount());
  next_seq_ = 1;
  ties_.random().reseed(seed_);
  counts_.countStarts(starts);
}

bool CoverageAgent::chooseNext(VertexId current, CountUpdate* update) {
  if (!algorithm_.decide(counts_, current, robot_, next_seq_, ties_, update)) return false;
  ++next_seq_;
  filter_.accept(robot_, update->seq);  // the echo from the topic is then a duplicate
  counts_.apply(*update);
  return true;
}

bool CoverageAgent::receive(const CountUpdate& update) {
  if (!filter_.accept(update.robot, update.seq)) return false;
  counts_.apply(update);
  return true;
}

bool CoverageAgent::believesCoverageComplete(int min_visits) const {
  for (VertexId v : algorithm_.graph().vertices())
    if (counts_.visits(v) < min_visits) return false;
  return true;
}

}  // namespace swarm_coverage
