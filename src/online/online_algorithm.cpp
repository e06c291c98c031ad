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

// ---- Node Counting ----

VertexId NodeCounting::chooseNext(const CountMap& counts, VertexId current, TieBreaker& ties) const {
  return argminNeighbour(current, ties, [&counts](int, VertexId w) { return counts.visits(w); });
}

void NodeCounting::describeChange(const CountMap&, CountUpdate*) const {
  // visit_increment = 1 for `to` (set by decide) is the whole change.
}

// ---- LRTA* ----

VertexId Lrta::chooseNext(const CountMap& counts, VertexId current, TieBreaker& ties) const {
  return argminNeighbour(current, ties, [&counts](int, VertexId w) { return counts.lrta(w); });
}

void Lrta::describeChange(const CountMap& counts, CountUpdate* update) const {
  const int value = 1 + counts.lrta(update->to);
  update->lrta_value = value > counts.lrta(update->from) ? value : counts.lrta(update->from);
}

// ---- Edge Counting ----

VertexId EdgeCounting::chooseNext(const CountMap& counts, VertexId current, TieBreaker& ties) const {
  const int base = edgeIndex().offset(current);
  return argminNeighbour(current, ties, [&counts, base](int i, VertexId) { return counts.edgeCount(base + i); });
}

void EdgeCounting::describeChange(const CountMap&, CountUpdate* update) const { update->edge_increment = 1; }

// ---- PatrolGRAPH* ----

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

// ---- factory ----

std::unique_ptr<OnlineCoverageAlgorithm> makeOnlineAlgorithm(const std::string& name, const NavigationGraph& graph) {
  if (name == "nc") return std::unique_ptr<OnlineCoverageAlgorithm>(new NodeCounting(graph));
  if (name == "lrta") return std::unique_ptr<OnlineCoverageAlgorithm>(new Lrta(graph));
  if (name == "ec") return std::unique_ptr<OnlineCoverageAlgorithm>(new EdgeCounting(graph));
  if (name == "pg") return std::unique_ptr<OnlineCoverageAlgorithm>(new PatrolGraphStar(graph));
  throw std::invalid_argument("unknown online algorithm '" + name + "' (expected nc, lrta, ec or pg)");
}

std::vector<std::string> onlineAlgorithmNames() { return {"nc", "lrta", "ec", "pg"}; }

// ---- CoverageAgent ----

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
