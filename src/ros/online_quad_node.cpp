#include "swarm_coverage/ros/online_quad_node.h"

#include <std_msgs/UInt32.h>

#include <cmath>

#include "swarm_coverage/core/bfs_distances.h"
#include "swarm_coverage/core/seeded_random.h"
#include "swarm_coverage/online/online_algorithm_factory.h"
#include "swarm_coverage/online/patrol_graph_star.h"
#include "swarm_coverage/online/offline_phase_cache.h"
#include "swarm_coverage/ros/conversions.h"
#include "swarm_coverage/ros/intra_process.h"
#include "swarm_coverage/ros/offline_network.h"
#include "swarm_coverage/ros/topic_names.h"

namespace swarm_coverage {
namespace {

std::int64_t wallNanoseconds() { return static_cast<std::int64_t>(ros::WallTime::now().toNSec()); }

}  // namespace

OnlineQuadParams OnlineQuadParams::read(const ParameterReader& params, const std::vector<std::string>& positional) {
  if (positional.size() > 6)
    throw ParameterError("too many positional arguments (" + std::to_string(positional.size()) +
                         "); thesis Table 7.1: ROBOT_ID MAP Z CONTROL_MODE START_VERTEX MIN_VISITS");
  OnlineQuadParams p;
  const auto given = [&](std::size_t i) { return positional.size() > i; };
  p.robot_id = given(0) ? parsePositionalInt("1 (robot id)", positional[0]) : params.requiredInt("robot_id");
  p.robots = params.requiredInt("robots");
  p.map_file = given(1) ? positional[1] : params.requiredString("map");
  p.z = given(2) ? parsePositionalDouble("3 (flight height z)", positional[2]) : params.optionalDouble("z", p.z);
  p.control_mode = parseControlMode(given(3) ? positional[3] : params.optionalString("control_mode", "sim"));
  p.starts_text = params.optionalString("starts", "");
  p.start = given(4) ? parsePositionalInt("5 (start vertex)", positional[4]) : params.optionalInt("start", -1);
  p.min_visits =
      given(5) ? parsePositionalInt("6 (min visits)", positional[5]) : params.optionalInt("min_visits", p.min_visits);
  p.seed = params.optionalInt("seed", p.seed);
  p.frame_id = params.optionalString("frame_id", p.frame_id);
  p.allow_unreachable = params.optionalBool("allow_unreachable", p.allow_unreachable);
  p.wait_for_monitor = params.optionalBool("wait_for_monitor", p.wait_for_monitor);
  p.wait_for_run = params.optionalBool("wait_for_run", p.wait_for_run);
  p.heartbeat_period = params.optionalDouble("heartbeat_period", p.heartbeat_period);
  p.start_held = params.optionalBool("start_held", p.start_held);
  p.planner.crit_dist = params.optionalDouble("crit_dist", p.planner.crit_dist);
  p.planner.reach_threshold = params.optionalDouble("reach_threshold", p.planner.reach_threshold);
  p.planner.mode = p.control_mode;
  p.uniform_p = params.optionalBool("uniform_p", p.uniform_p);
  p.epsilon = params.optionalDouble("epsilon", p.epsilon);
  p.offline_cache = params.optionalString("offline_cache", defaultOfflinePhaseCacheDir());
  p.drop_probability = params.optionalDouble("drop_probability", p.drop_probability);
  p.latency_log = params.optionalString("latency_log", "");
  const std::string latency_dir = params.optionalString("/latency_log_dir", "");
  if (p.latency_log.empty() && !latency_dir.empty())
    p.latency_log = latency_dir + "/quad_" + std::to_string(p.robot_id) + "_updates.csv";

  if (p.robots < 1) throw ParameterError("parameter ~robots must be at least 1, not " + std::to_string(p.robots));
  if (p.robot_id < 0 || p.robot_id >= p.robots)
    throw ParameterError("robot id " + std::to_string(p.robot_id) + " is out of range 0.." +
                         std::to_string(p.robots - 1) + " (~robots is " + std::to_string(p.robots) + ")");
  if (p.min_visits < 1)
    throw ParameterError("parameter ~min_visits (positional argument 6) must be at least 1, not " +
                         std::to_string(p.min_visits));
  if (!std::isfinite(p.z)) throw ParameterError("flight height z must be a finite number");
  if (p.seed < 0) throw ParameterError("parameter ~seed must be non-negative");
  requirePositive(p.heartbeat_period, "heartbeat_period", "[s]");
  if (!(p.epsilon > 0.0 && p.epsilon <= 0.25))
    throw ParameterError("parameter ~epsilon must be in (0, 0.25], not " + std::to_string(p.epsilon));
  if (!(p.drop_probability >= 0.0 && p.drop_probability <= 1.0))
    throw ParameterError("parameter ~drop_probability must be in [0, 1], not " + std::to_string(p.drop_probability));
  return p;
}

OnlineQuadNode::OnlineQuadNode(ros::NodeHandle node, ros::NodeHandle private_node, const std::string& algorithm,
                               const std::vector<std::string>& positional)
    : OnlineQuadNode(std::move(node), std::move(private_node), algorithm, positional, PoseFeed::kOwnTopics) {}

OnlineQuadNode::OnlineQuadNode(ros::NodeHandle node, ros::NodeHandle private_node, const std::string& algorithm,
                               const std::vector<std::string>& positional, PoseFeed feed)
    : params_(OnlineQuadParams::read(ParameterReader(private_node), positional)), node_(std::move(node)) {
  // All robots count all starts: with only this robot's start (thesis positional use) the starts list is it.
  std::string starts_text = params_.starts_text;
  if (starts_text.empty() && params_.start >= 0) {
    if (params_.robots > 1)
      ROS_WARN("robot %d: ~starts not given; only this robot's start %d is counted as visited", params_.robot_id,
               params_.start);
    starts_text = std::to_string(params_.start);
  }
  problem_ = loadCoverageProblemParameters(params_.map_file, starts_text, params_.robots, params_.allow_unreachable);
  start_ = problem_.starts[static_cast<std::size_t>(params_.robot_id)];
  if (params_.start >= 0 && params_.start != start_)
    throw ParameterError("start vertex " + std::to_string(params_.start) + " of robot " +
                         std::to_string(params_.robot_id) + " disagrees with ~starts (" + params_.starts_text + ")");
  std::vector<VertexId> counted = problem_.starts;
  if (params_.starts_text.empty() && params_.start >= 0) counted = {start_};

  try {
    if (algorithm == "pg" && !params_.uniform_p && problem_.graph.components().count() == 1) {
      TransitionOptimizerOptions offline;
      offline.epsilon = params_.epsilon;
      const CachedOfflinePhase phase =
          optimizeTransitionMatrixCached(problem_.graph, {}, offline, params_.offline_cache);
      if (!phase.warning.empty()) ROS_WARN("robot %d: %s", params_.robot_id, phase.warning.c_str());
      ROS_INFO("robot %d: offline phase %s (%s): residual %.3g, bound %.3g, %s, %.1f s", params_.robot_id,
               phase.from_cache ? "read from the cache" : "computed", phase.result.method.c_str(),
               phase.result.residual, phase.result.lower_bound,
               phase.result.certified ? "certified" : "not certified", phase.result.seconds);
      algorithm_.reset(new PatrolGraphStar(problem_.graph, phase.result.p));
    } else {
      algorithm_ = makeOnlineAlgorithm(algorithm, problem_.graph);
    }
    agent_ = std::make_unique<CoverageAgent>(*algorithm_, params_.robot_id, params_.robots,
                                             robotSeed(static_cast<std::uint64_t>(params_.seed), params_.robot_id));
    planner_ = std::make_unique<WaypointPlanner>(problem_.graph.map(), params_.z, params_.planner);
  } catch (const std::invalid_argument& e) {
    throw ParameterError(e.what());
  }
  agent_->reset(counted);
  if (!params_.latency_log.empty())
    latency_log_ = std::make_unique<UpdateLatencyLog>(params_.latency_log, params_.robot_id);
  expected_subscribers_ = params_.robots + (params_.wait_for_monitor ? 1 : 0);

  const int queue = 1000;  // never drop an update because a callback was slow
  update_pub_ = node_.advertise<CountUpdateStamped>(kUpdateTopic, queue);
  update_sub_ =
      node_.subscribe(kUpdateTopic, queue, &OnlineQuadNode::onUpdate, this, ros::TransportHints().tcpNoDelay());
  noteSubscriber(node_, kUpdateTopic);
  target_pub_ = node_.advertise<geometry_msgs::PoseStamped>(targetTopic(params_.robot_id), 10);
  if (feed == PoseFeed::kOwnTopics) {
    pose_sub_ = node_.subscribe(poseTopic(params_.robot_id), 10, &OnlineQuadNode::onPose, this,
                                ros::TransportHints().tcpNoDelay());
    noteSubscriber(node_, poseTopic(params_.robot_id));
  }
  held_ = params_.start_held;
  ctrl_sub_ = node_.subscribe(kCtrlSignalTopic, 10, &OnlineQuadNode::onCtrlSignal, this);
  if (params_.drop_probability > 0.0) {
    const std::uint64_t kLossStream = 0x6C6F7373ULL;  // "loss": a stream apart from the tie-breaking one
    loss_random_.reseed(robotSeed(static_cast<std::uint64_t>(params_.seed) ^ kLossStream, params_.robot_id));
    dropped_pub_ = node_.advertise<std_msgs::UInt32>(droppedUpdatesTopic(params_.robot_id), 1, true);
    publishDroppedCount();
  }
  lifecycle_ = std::make_unique<RunLifecycle>(node_, "robot " + std::to_string(params_.robot_id));
  heartbeat_ = std::make_unique<RobotHeartbeat>(
      node_, params_.robot_id, params_.heartbeat_period,
      [this] { return has_pose_ && target_pub_.getNumSubscribers() > 0; }, [this] { return networkReady(); });
  ROS_INFO("robot %d/%d (%s) on %s: start %d, z %.2f m, %s mode, min visits %d", params_.robot_id, params_.robots,
           algorithm_->name().c_str(), params_.map_file.c_str(), start_, params_.z,
           params_.control_mode == ControlMode::kSim ? "sim" : "field", params_.min_visits);
}

bool OnlineQuadNode::networkReady() {
  if (network_ready_) return true;  // checked before the first decision only: robots may fail later
  const int n = subscriberCount(update_pub_);
  network_ready_ = n >= expected_subscribers_;
  if (network_ready_) return true;
  ROS_INFO_THROTTLE(5.0, "robot %d: waiting for %d subscribers on %s (%d so far)", params_.robot_id,
                    expected_subscribers_, update_pub_.getTopic().c_str(), n);
  return false;
}

void OnlineQuadNode::onPose(const geometry_msgs::PoseStamped& pose) {
  geometry_msgs::PoseStamped target;
  if (answerPose(pose, &target)) publishShared(target_pub_, std::move(target));
}

bool OnlineQuadNode::answerPose(const geometry_msgs::PoseStamped& pose, geometry_msgs::PoseStamped* target) {
  const Eigen::Vector3d position = positionOf(pose);
  has_pose_ = true;
  if (!planner_->hasTarget()) planner_->setTargetVertex(start_, position);  // take off to the start
  if (planner_->update(position) && !finished_) {
    if (held_ || stopped_ || returning_ || landing_)
      obeyCommandAt(planner_->targetVertex(), position);
    else
      decideAt(planner_->targetVertex(), position);
  }
  *target = toPoseStamped(commandedTarget(), params_.frame_id, ros::Time::now());
  return true;
}

void OnlineQuadNode::onCtrlSignal(const QuadCtrlSignal& signal) {
  if (signal.robot != QuadCtrlSignal::ALL_ROBOTS && signal.robot != params_.robot_id) return;
  switch (signal.command) {
    case QuadCtrlSignal::HOLD:
      held_ = true;
      break;
    case QuadCtrlSignal::START:
    case QuadCtrlSignal::RESUME:
      held_ = false;
      break;
    case QuadCtrlSignal::STOP:
      stopped_ = true;
      break;
    case QuadCtrlSignal::RETURN:
      returning_ = true;
      break;
    case QuadCtrlSignal::LAND:
      landing_ = true;
      break;
    default:
      ROS_WARN("robot %d: ignoring %s on %s", params_.robot_id, commandName(signal.command), kCtrlSignalTopic);
      return;
  }
  ROS_INFO("robot %d: %s", params_.robot_id, commandName(signal.command));
}

void OnlineQuadNode::obeyCommandAt(VertexId current, const Eigen::Vector3d& position) {
  if (landing_ || !returning_ || current == start_) return;  // hover (or descend) here
  const std::vector<VertexId> home = bfsTree(problem_.graph, current).pathTo(start_);
  if (home.size() >= 2) planner_->setTargetVertex(home[1], position);
}

Eigen::Vector3d OnlineQuadNode::commandedTarget() const {
  Eigen::Vector3d target = planner_->command();
  if (landing_ && planner_->targetReached()) target.z() = 0.0;
  return target;
}

void OnlineQuadNode::decideAt(VertexId current, const Eigen::Vector3d& position) {
  if (!networkReady()) return;  // hover at `current` until every robot and the monitor listen
  if (params_.wait_for_run && !lifecycle_->started()) return;  // ... and until the monitor starts the run
  if (agent_->believesCoverageComplete(params_.min_visits)) {
    finished_ = true;
    ROS_INFO("robot %d: coverage complete (every vertex visited >= %d times); hovering at %d", params_.robot_id,
             params_.min_visits, current);
    return;
  }
  CountUpdate update;
  if (!agent_->chooseNext(current, &update)) {
    finished_ = true;
    ROS_WARN("robot %d: vertex %d has no neighbour; hovering", params_.robot_id, current);
    return;
  }
  if (latency_log_) latency_log_->published(update.robot, update.seq, wallNanoseconds());
  publishShared(update_pub_, toMessage(update, ros::Time::now()));
  planner_->setTargetVertex(update.to, position);
}

void OnlineQuadNode::publishDroppedCount() {
  std_msgs::UInt32 count;
  count.data = dropped_updates_;
  dropped_pub_.publish(count);
}

void OnlineQuadNode::onUpdate(const CountUpdateStamped& message) {
  if (message.robot != params_.robot_id && loss_random_.bernoulli(params_.drop_probability)) {
    ++dropped_updates_;
    publishDroppedCount();
    return;
  }
  if (latency_log_) latency_log_->received(message.robot, message.seq, wallNanoseconds());
  try {
    agent_->receive(fromMessage(message));
  } catch (const std::exception& e) {  // a malformed message from elsewhere must not stop this robot
    ROS_WARN_THROTTLE(1.0, "robot %d: ignoring update %u of robot %d: %s", params_.robot_id, message.seq, message.robot,
                      e.what());
  }
}

int runOnlineQuadNode(const std::string& algorithm, int argc, char** argv) {
  return runNode<OnlineQuadNode>(algorithm, positionalArguments(argc, argv));
}

}  // namespace swarm_coverage
