#include "swarm_coverage/online/online_algorithm_factory.h"

#include <stdexcept>

#include "swarm_coverage/online/edge_counting.h"
#include "swarm_coverage/online/lrta.h"
#include "swarm_coverage/online/node_counting.h"
#include "swarm_coverage/online/patrol_graph_star.h"

namespace swarm_coverage {

std::unique_ptr<OnlineCoverageAlgorithm> makeOnlineAlgorithm(const std::string& name, const NavigationGraph& graph) {
  if (name == "nc") return std::make_unique<NodeCounting>(graph);
  if (name == "lrta") return std::make_unique<Lrta>(graph);
  if (name == "ec") return std::make_unique<EdgeCounting>(graph);
  if (name == "pg") return std::make_unique<PatrolGraphStar>(graph);
  throw std::invalid_argument("unknown online algorithm '" + name + "' (expected nc, lrta, ec or pg)");
}

std::vector<std::string> onlineAlgorithmNames() { return {"nc", "lrta", "ec", "pg"}; }

}  // namespace swarm_coverage
