#include "swarm_coverage/offline/replan_mission.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "swarm_coverage/offline/coverage_planner.h"
#include "swarm_coverage/offline/replan.h"

namespace swarm_coverage {

namespace {

/// The point of the segment (ax, ay) - (bx, by) nearest to (px, py) [m], in *cx, *cy; returns its distance [m].
double nearestOnSegment(double px, double py, double ax, double ay, double bx, double by, double* cx, double* cy) {
  const double ux = bx - ax, uy = by - ay;
  const double length2 = ux * ux + uy * uy;
  double t = length2 > 0.0 ? ((px - ax) * ux + (py - ay) * uy) / length2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  *cx = ax + t * ux;
  *cy = ay + t * uy;
  return std::hypot(px - *cx, py - *cy);
}

}  // namespace

ReplanningMission::ReplanningMission(const NavigationGraph& graph, std::vector<VertexId> starts,
                                     std::vector<Path> walks, int max_replans)
    : graph_(graph), starts_(std::move(starts)), max_replans_(max_replans) {
  if (starts_.empty()) throw std::invalid_argument("ReplanningMission: no robots");
  if (walks.size() != starts_.size())
    throw std::invalid_argument("ReplanningMission: " + std::to_string(walks.size()) + " walks for " +
                                std::to_string(starts_.size()) + " robots");
  if (max_replans < 0) throw std::invalid_argument("ReplanningMission: max_replans must be >= 0");
  robots_.resize(starts_.size());
  for (std::size_t i = 0; i < starts_.size(); ++i) {
    const std::string defect = describeWalkDefect(graph_, walks[i]);
    if (!defect.empty()) throw std::invalid_argument("ReplanningMission: robot " + std::to_string(i) + ": " + defect);
    if (walks[i].front() != starts_[i])
      throw std::invalid_argument("ReplanningMission: robot " + std::to_string(i) + "'s walk does not start at " +
                                  std::to_string(starts_[i]));
    robots_[i].plan = std::move(walks[i]);
    robots_[i].flown = {starts_[i]};
  }
}

ReplanningMission::~ReplanningMission() = default;

const ReplanningMission::Robot& ReplanningMission::at(int robot) const {
  if (robot < 0 || robot >= robotCount())
    throw std::out_of_range("ReplanningMission: no robot " + std::to_string(robot));
  return robots_[static_cast<std::size_t>(robot)];
}

ReplanningMission::Robot& ReplanningMission::at(int robot) {
  return const_cast<Robot&>(static_cast<const ReplanningMission*>(this)->at(robot));
}

VertexId ReplanningMission::nextVertex(int robot) const {
  const Robot& r = at(robot);
  return r.reached + 1 < r.plan.size() ? r.plan[r.reached + 1] : -1;
}

bool ReplanningMission::advance(int robot) {
  Robot& r = at(robot);
  if (!r.alive || r.reached + 1 >= r.plan.size()) return false;
  ++r.reached;
  r.flown.push_back(r.plan[r.reached]);
  if (r.reported && r.reached + 1 == r.plan.size()) r.done = true;
  return true;
}

bool ReplanningMission::observePosition(int robot, double x, double y, double tolerance) {
  Robot& r = at(robot);
  if (!r.seen) {
    r.last_x = x;
    r.last_y = y;
    r.seen = true;
  }
  const GridMap& map = graph_.map();
  bool advanced = false;
  double from_x = r.last_x, from_y = r.last_y;
  while (r.alive) {
    const VertexId next = nextVertex(robot);
    double cx = 0.0, cy = 0.0;
    if (next < 0 ||
        nearestOnSegment(map.cellCenterX(next), map.cellCenterY(next), from_x, from_y, x, y, &cx, &cy) >= tolerance)
      break;
    if (!advance(robot)) break;
    advanced = true;
    from_x = cx;
    from_y = cy;
  }
  r.last_x = x;
  r.last_y = y;
  return advanced;
}

std::vector<Path> ReplanningMission::flownPaths() const {
  std::vector<Path> flown;
  for (const Robot& r : robots_) flown.push_back(r.flown);
  return flown;
}

std::vector<VertexId> ReplanningMission::missingVertices() const { return unvisitedVertices(graph_, flownPaths()); }

bool ReplanningMission::reportCompleted(int robot, std::uint32_t plan_id) {
  Robot& r = at(robot);
  if (!r.alive || r.plan_id != plan_id || r.reported) return false;
  r.reported = true;
  if (r.reached + 1 == r.plan.size()) r.done = true;
  return true;
}

bool ReplanningMission::acceptCompletion(int robot) {
  Robot& r = at(robot);
  if (!r.alive || !r.reported) return false;
  r.done = true;
  return true;
}

std::vector<int> ReplanningMission::fail(int robot, double time_s, const std::string& reason) {
  Robot& r = at(robot);
  if (!r.alive) return {};
  r.alive = false;
  failures_.push_back(Failure{robot, time_s, reason});
  if (missingVertices().empty()) return {};
  return replan();
}

std::vector<int> ReplanningMission::replan() {
  std::vector<int> survivors;
  std::vector<ReplanRobot> replan_robots;
  for (int i = 0; i < robotCount(); ++i) {
    const Robot& r = robots_[static_cast<std::size_t>(i)];
    if (!r.alive) continue;
    survivors.push_back(i);
    replan_robots.push_back(ReplanRobot{r.flown.back(), starts_[static_cast<std::size_t>(i)]});
  }
  if (survivors.empty()) return {};
  if (!paths_) {
    if (graph_.vertexCount() <= kMaxAllPairsVertices)
      paths_ = std::make_unique<AllPairsPaths>(graph_);
    else
      paths_ = std::make_unique<OraclePaths>(graph_);
  }
  std::vector<VertexId> targets;
  out_of_reach_ = 0;
  for (VertexId v : missingVertices()) {
    bool reachable = false;
    for (const ReplanRobot& r : replan_robots) reachable = reachable || paths_->distance(r.current, v) >= 0;
    if (reachable)
      targets.push_back(v);
    else
      ++out_of_reach_;
  }
  const std::vector<Path> walks = replanWalks(graph_, *paths_, replan_robots, targets);
  ++plan_counter_;
  ++replans_;
  for (std::size_t k = 0; k < survivors.size(); ++k) {
    Robot& r = robots_[static_cast<std::size_t>(survivors[k])];
    r.plan_id = plan_counter_;
    r.plan = walks[k];
    r.reached = 0;
    r.done = false;
    r.reported = false;
  }
  return survivors;
}

ReplanningMission::Status ReplanningMission::update(std::vector<int>* replanned) {
  if (replanned) replanned->clear();
  bool any_alive = false;
  for (const Robot& r : robots_) {
    if (r.alive && !r.done) return Status::kRunning;
    any_alive = any_alive || r.alive;
  }
  if (!any_alive) return Status::kNoRobotsLeft;
  const std::vector<VertexId> missing = missingVertices();
  if (missing.empty()) return Status::kComplete;
  // Vertices nobody is left to reach cannot be replanned: the run ends incomplete.
  if (replans_ >= max_replans_ || (replans_ > 0 && out_of_reach_ == static_cast<int>(missing.size())))
    return Status::kReplanLimit;
  const std::vector<int> robots = replan();
  if (replanned) *replanned = robots;
  return Status::kRunning;
}

}  // namespace swarm_coverage
