#include "swarm_coverage/ros/kernel_node.h"

#include <nav_msgs/Path.h>
#include <std_msgs/Float32.h>

#include <chrono>
#include <sstream>

#include "swarm_coverage/QuadCtrlSignal.h"
#include "swarm_coverage/core/atomic_file.h"
#include "swarm_coverage/core/coverage_report.h"
#include "swarm_coverage/core/json_writer.h"
#include "swarm_coverage/ros/conversions.h"
#include "swarm_coverage/ros/intra_process.h"
#include "swarm_coverage/ros/mission_command.h"
#include "swarm_coverage/ros/offline_network.h"
#include "swarm_coverage/ros/sim_report.h"
#include "swarm_coverage/ros/topic_names.h"

namespace swarm_coverage {

namespace {

/// The checks of the kernel run every this many wall seconds (timeouts themselves are in ROS time).
constexpr double kTickPeriod = 0.05;
/// Replans allowed beyond one per robot failure (for vertices whose poses were missed).
constexpr int kExtraReplans = 5;
/// After the ground station's return / land: the run ends at the latest this long after it [s of ROS time].
constexpr double kAbortGrace = 60.0;

std::string knownAlgorithms() {
  std::string names;
  for (const std::string& name : algorithmNames()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

}  // namespace

KernelParams KernelParams::read(const ParameterReader& params, const std::vector<std::string>& positional) {
  if (positional.size() > 2)
    throw ParameterError("too many positional arguments (" + std::to_string(positional.size()) +
                         "); thesis Table 7.1 (offline kernelNode): MAP ROBOTS");
  KernelParams p;
  p.map_file = positional.size() > 0 ? positional[0] : params.requiredString("map");
  p.robots =
      positional.size() > 1 ? parsePositionalInt("2 (# of robots)", positional[1]) : params.requiredInt("robots");
  p.report_file = params.requiredString("report");
  p.starts_text = params.optionalString("starts", "");
  p.algorithm = params.optionalString("algorithm", "");
  p.planner.time_limit_s = params.optionalDouble("time_limit", p.planner.time_limit_s);
  const int seed = params.optionalInt("seed", static_cast<int>(p.planner.seed));
  p.min_visits = params.optionalInt("min_visits", p.min_visits);
  p.timeout = params.optionalDouble("timeout", p.timeout);
  p.min_wall_silence = params.optionalDouble("min_wall_silence", p.min_wall_silence);
  p.startup_timeout = params.optionalDouble("startup_timeout", p.startup_timeout);
  p.run_timeout = params.optionalDouble("run_timeout", p.run_timeout);
  p.resend_period = params.optionalDouble("resend_period", p.resend_period);
  p.arrival_tolerance = params.optionalDouble("arrival_tolerance", p.arrival_tolerance);
  p.shutdown_delay = params.optionalDouble("shutdown_delay", p.shutdown_delay);
  p.wait_for_start = params.optionalBool("wait_for_start", p.wait_for_start);
  p.sim_kind = params.optionalString("sim_kind", p.sim_kind);
  p.frame_id = params.optionalString("frame_id", p.frame_id);
  p.allow_unreachable = params.optionalBool("allow_unreachable", p.allow_unreachable);
  p.sim_service = params.optionalString("sim_service", "");

  if (p.robots < 1) throw ParameterError("the number of robots must be at least 1, not " + std::to_string(p.robots));
  if (p.report_file.empty()) throw ParameterError("parameter ~report must name the result JSON file");
  PlannerAlgorithm algorithm;
  if (!p.algorithm.empty() && !parseAlgorithm(p.algorithm, &algorithm))
    throw ParameterError("parameter ~algorithm: unknown planner '" + p.algorithm + "' (one of " + knownAlgorithms() +
                         ")");
  if (seed < 0) throw ParameterError("parameter ~seed must be non-negative");
  p.planner.seed = static_cast<std::uint32_t>(seed);
  if (p.min_visits < 1) throw ParameterError("parameter ~min_visits must be at least 1");
  requireNonNegative(p.planner.time_limit_s, "time_limit", "[s]");
  requirePositive(p.timeout, "timeout", "[s]");
  requireNonNegative(p.min_wall_silence, "min_wall_silence", "[s]");
  requirePositive(p.startup_timeout, "startup_timeout", "[s]");
  requireNonNegative(p.run_timeout, "run_timeout", "[s] (0: none)");
  requirePositive(p.resend_period, "resend_period", "[s]");
  requirePositive(p.arrival_tolerance, "arrival_tolerance", "[m]");
  requireNonNegative(p.shutdown_delay, "shutdown_delay", "[s]");
  return p;
}

KernelNode::KernelNode(ros::NodeHandle node, ros::NodeHandle private_node, const std::vector<std::string>& positional)
    : params_(KernelParams::read(ParameterReader(private_node), positional)),
      problem_(loadCoverageProblemParameters(params_.map_file, params_.starts_text, params_.robots,
                                             params_.allow_unreachable)),
      wall_start_(ros::WallTime::now()),
      node_(std::move(node)) {
  PlannerAlgorithm algorithm = defaultAlgorithm(problem_.graph.vertexCount());
  if (!params_.algorithm.empty()) parseAlgorithm(params_.algorithm, &algorithm);
  if (params_.min_visits > 1)
    ROS_WARN("kernelNode: ~min_visits %d requested; offline plans visit every free cell at least once",
             params_.min_visits);
  const auto begin = std::chrono::steady_clock::now();
  try {
    plan_ = planCoverage(problem_.graph, problem_.starts, algorithm, params_.planner);
  } catch (const std::invalid_argument& e) {
    throw ParameterError("planner " + algorithmName(algorithm) + " on " + params_.map_file + ": " + e.what());
  }
  plan_runtime_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (plan_.plan.status != PlanStatus::kComplete)
    throw ParameterError("planner " + algorithmName(algorithm) + " could not complete the coverage of " +
                         params_.map_file + ": " + std::to_string(plan_.plan.unvisited) +
                         " free cells not reached (try another ~algorithm)");

  mission_ = std::make_unique<ReplanningMission>(problem_.graph, problem_.starts, plan_.plan.walks,
                                                 params_.robots + kExtraReplans);
  links_.resize(static_cast<std::size_t>(params_.robots));

  const int queue = 100;
  const bool latch = true;
  command_pub_ = node_.advertise<QuadCtrlSignal>(kCtrlSignalTopic, queue);
  coverage_pub_ = node_.advertise<std_msgs::Float32>(kCoverageTopic, 1, latch);
  completed_sub_ =
      node_.subscribe(kPathCompletedTopic, queue, &KernelNode::onCompleted, this, ros::TransportHints().tcpNoDelay());
  for (int i = 0; i < params_.robots; ++i) {
    trail_pubs_.push_back(node_.advertise<nav_msgs::Path>(trailTopic(i), 1, latch));
    pose_subs_.push_back(node_.subscribe<geometry_msgs::PoseStamped>(
        poseTopic(i), queue, [this, i](const geometry_msgs::PoseStamped::ConstPtr& pose) { onPose(i, *pose); },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
    noteSubscriber(node_, poseTopic(i));
    vehicle_state_subs_.push_back(node_.subscribe<FieldVehicleState>(
        "quad_" + std::to_string(i) + "/state", 10,
        [this, i](const FieldVehicleState::ConstPtr& state) { onVehicleState(i, *state); }));
  }
  timer_ = node_.createWallTimer(ros::WallDuration(kTickPeriod), &KernelNode::onTimer, this);
  command_service_ = node_.advertiseService(kMissionCommandService, &KernelNode::onMissionCommand, this);
  FailureDetectorParams detection;
  detection.timeout_s = params_.timeout;
  detection.min_wall_silence_s = params_.min_wall_silence;
  detector_ = std::make_unique<FailureDetector>(params_.robots, detection);
  ros::NodeHandle heartbeat_node(node_);
  heartbeat_node.setCallbackQueue(&heartbeat_queue_);
  gatekeeper_ = std::make_unique<RunGatekeeper>(
      heartbeat_node, params_.robots, params_.startup_timeout, [this](StartupGate::State state) { onGate(state); },
      [this](const Heartbeat& heartbeat) { onHeartbeat(heartbeat); });
  publishState();
  ROS_INFO("kernelNode: %s planned %d robots on %s (%d free cells) in %.2f s: max length %d, lower bound %d",
           algorithmName(algorithm).c_str(), params_.robots, params_.map_file.c_str(), problem_.graph.vertexCount(),
           plan_runtime_s_, computePathMetrics(plan_.plan.walks).max_length, plan_.lower_bound.value);
}

double KernelNode::elapsed() const {
  if (!started_) return 0.0;
  const ros::Time now = ros::Time::now();
  return now < start_time_ ? 0.0 : (now - start_time_).toSec();
}

void KernelNode::sendCommand(int i) {
  RobotLink& link = links_[static_cast<std::size_t>(i)];
  link.last_sent = ros::Time::now();
  const std::uint8_t command = mission_->replanned(i) ? QuadCtrlSignal::REPLAN : QuadCtrlSignal::START;
  command_pub_.publish(makeCtrlSignal(command, i, mission_->planId(i), mission_->plan(i), link.last_sent));
}

void KernelNode::onHeartbeat(const Heartbeat& heartbeat) {
  if (done_) return;
  links_[static_cast<std::size_t>(heartbeat.robot)].plan_in_hand = heartbeat.plan_id;
  detector_->heard(heartbeat.robot, heartbeat.seq, heartbeat.header.stamp.toSec(), ros::Time::now().toSec(),
                   ros::WallTime::now().toSec());
}

void KernelNode::onGate(StartupGate::State state) {
  if (done_) return;
  if (state == StartupGate::State::kOpen) {
    gate_open_ = true;
    detector_->start(ros::Time::now().toSec(), ros::WallTime::now().toSec());
    return;
  }
  std::string missing;
  for (int robot : gatekeeper_->gate().missing()) missing += (missing.empty() ? "" : ", ") + std::to_string(robot);
  ROS_ERROR("kernelNode: %d of %d robots not ready after %.0f s (wall): %s; the run ends",
            static_cast<int>(gatekeeper_->gate().missing().size()), params_.robots, params_.startup_timeout,
            missing.c_str());
  finish("startup_timeout");
}

void KernelNode::onVehicleState(int i, const FieldVehicleState& state) {
  if (done_) return;
  if (state.in_plan) return;
  const bool lost = state.link == FieldVehicleState::LINK_LOST || state.link == FieldVehicleState::LINK_RECOVERED;
  fail(i, lost ? "field link lost (quad_" + std::to_string(i) + "/state)" : "field vehicle: " + state.last_error);
}

void KernelNode::onPose(int i, const geometry_msgs::PoseStamped& pose) {
  if (done_) return;
  const Eigen::Vector3d position = positionOf(pose);
  RobotLink& link = links_[static_cast<std::size_t>(i)];
  link.x = position.x();
  link.y = position.y();
  link.z = position.z();
  link.has_pose = true;
  link.flown.add(position.x(), position.y(), position.z());
  if (!mission_->observePosition(i, position.x(), position.y(), params_.arrival_tolerance)) return;
  dirty_ = true;
  if (mission_->done(i)) checkDone();
}

void KernelNode::onCompleted(const PathCompleted& report) {
  if (done_ || report.robot < 0 || report.robot >= params_.robots) return;
  const int i = report.robot;
  if (!mission_->alive(i) || report.plan_id != mission_->planId(i) || mission_->done(i)) return;  // stale
  if (report.status == PathCompleted::FAILED) {
    fail(i, "reported FAILED for plan " + std::to_string(report.plan_id));
  } else if (report.status == PathCompleted::COMPLETED && mission_->reportCompleted(i, report.plan_id)) {
    links_[static_cast<std::size_t>(i)].reported_at = ros::Time::now();
    ROS_INFO("kernelNode: robot %d completed plan %u", i, report.plan_id);
  }
  checkDone();
}

void KernelNode::onTimer(const ros::WallTimerEvent& /*event*/) {
  if (done_) return;
  heartbeat_queue_.callAvailable(ros::WallDuration(0.0));  // the heartbeats that came, whatever waits before them
  if (done_) return;
  const ros::Time now = ros::Time::now();
  if (now.isZero()) return;  // no /clock yet
  // the ground station gave the mission up: wait for the robots, then end
  if (!abort_command_.empty()) {
    if (missionAbortDone() || (now - abort_at_).toSec() > kAbortGrace) finish(abort_command_);
    return;
  }
  if (!gate_open_) return;  // the gatekeeper's poll opens it (or ends the run)
  if (!started_ && params_.wait_for_start && !start_commanded_) {
    ROS_INFO_THROTTLE(10.0, "kernelNode: planned; waiting for the ground station's start (~wait_for_start)");
    return;
  }
  if (!started_) {
    started_ = true;
    start_time_ = now;
    started_wall_ = ros::WallTime::now();
    ROS_INFO("kernelNode: START to %d robots", params_.robots);
  }
  // a robot done with its plan is not judged, but stays watched: a replan that gives it work judges it again
  for (int i = 0; i < params_.robots; ++i) detector_->setJudged(i, mission_->alive(i) && !mission_->done(i));
  for (int i : detector_->check(now.toSec(), ros::WallTime::now().toSec())) {
    std::ostringstream why;
    why << "no heartbeat on " << heartbeatTopic(i) << ": the newest was sent " << detector_->silence(i, now.toSec())
        << " s ago (timeout " << params_.timeout << " s)";
    fail(i, why.str());
  }
  for (int i = 0; i < params_.robots && !done_; ++i) {
    RobotLink& link = links_[static_cast<std::size_t>(i)];
    if (!mission_->alive(i) || mission_->done(i)) continue;
    if (mission_->reported(i) && (now - link.reported_at).toSec() >= params_.resend_period) {
      ROS_WARN("kernelNode: robot %d reported plan %u completed but its pose was seen at %zu of %zu vertices", i,
               mission_->planId(i), mission_->reachedIndex(i) + 1, mission_->plan(i).size());
      mission_->acceptCompletion(i);
      continue;
    }
    const double period = params_.resend_period * (link.plan_in_hand == mission_->planId(i) ? 10.0 : 1.0);
    if (link.last_sent.isZero() || now < link.last_sent || (now - link.last_sent).toSec() >= period) sendCommand(i);
  }
  if (done_) return;
  if (params_.run_timeout > 0.0 && elapsed() > params_.run_timeout) {
    ROS_ERROR("kernelNode: run timeout after %.1f s", params_.run_timeout);
    finish("timeout");
    return;
  }
  checkDone();
  if (!done_ && dirty_) publishState();
}

void KernelNode::fail(int i, const std::string& reason) {
  if (!mission_->alive(i)) return;
  detector_->remove(i);
  const double time_s = elapsed();
  ROS_WARN("kernelNode: robot %d failed at %.2f s: %s (last seen at vertex %d)", i, time_s, reason.c_str(),
           mission_->flown(i).back());
  command_pub_.publish(makeCtrlSignal(QuadCtrlSignal::STOP, i, mission_->planId(i), {}, ros::Time::now()));
  sendReplan(mission_->fail(i, time_s, reason), "robot " + std::to_string(i) + " failed");
}

void KernelNode::sendReplan(const std::vector<int>& robots, const std::string& why) {
  if (robots.empty()) return;
  int longest = 0;
  for (int i : robots) {
    sendCommand(i);
    longest = std::max(longest, pathLength(mission_->plan(i)));
  }
  if (mission_->outOfReach() > 0)
    ROS_ERROR("kernelNode: %d unvisited cells are out of every surviving robot's reach", mission_->outOfReach());
  ROS_WARN("kernelNode: %s; plan %u shares the unvisited cells among %zu robots (longest new path %d)", why.c_str(),
           mission_->latestPlanId(), robots.size(), longest);
}

void KernelNode::checkDone() {
  if (done_ || !started_) return;
  const std::size_t missing = mission_->missingVertices().size();
  std::vector<int> replanned;
  switch (mission_->update(&replanned)) {
    case ReplanningMission::Status::kRunning:
      sendReplan(replanned, std::to_string(missing) + " cells were not seen visited");
      break;
    case ReplanningMission::Status::kComplete:
      finish("coverage");
      break;
    case ReplanningMission::Status::kNoRobotsLeft:
      finish("no-robots-left");
      break;
    case ReplanningMission::Status::kReplanLimit:
      finish("replan-limit");
      break;
  }
}

void KernelNode::publishState() {
  const ros::Time now = ros::Time::now();
  const int free_cells = problem_.graph.vertexCount();
  const int missing = static_cast<int>(mission_->missingVertices().size());
  std_msgs::Float32 coverage;
  coverage.data = free_cells > 0 ? static_cast<float>(free_cells - missing) / static_cast<float>(free_cells) : 1.0f;
  coverage_pub_.publish(coverage);
  for (int i = 0; i < params_.robots; ++i)
    trail_pubs_[static_cast<std::size_t>(i)].publish(toPathMessage(
        problem_.graph.map(), mission_->flown(i), links_[static_cast<std::size_t>(i)].z, params_.frame_id, now));
  dirty_ = false;
}

void KernelNode::finish(const std::string& ended_by) {
  done_ = true;
  const double sim_time = elapsed();
  const double wall_time = started_ ? (ros::WallTime::now() - started_wall_).toSec() : 0.0;
  std::vector<RobotResult> results;
  for (int i = 0; i < params_.robots; ++i) {
    results.push_back(RobotResult{i, problem_.starts[static_cast<std::size_t>(i)], mission_->flown(i)});
    results.back().distance_m = links_[static_cast<std::size_t>(i)].flown.metres();
  }
  CoverageReport report =
      makeCoverageReport(problem_.graph, params_.map_file, algorithmName(plan_.algorithm), std::move(results), 1);
  if (report.complete) report.completion_time_s = sim_time;
  report.lower_bound = plan_.lower_bound.value;
  report.lower_bound_kind = plan_.lower_bound.kind;
  report.runtime_s = (ros::WallTime::now() - wall_start_).toSec();
  if (params_.allow_unreachable) addUnreachableCells(&report, problem_.unreachable_cells);

  addSimulatorToReport(params_.sim_service, OwnSimFigures{params_.sim_kind, sim_time, wall_time}, "kernelNode",
                       &report);
  report.ended_by = ended_by;
  report.has_failures = true;
  for (const ReplanningMission::Failure& failure : mission_->failures())
    report.failures.push_back(FailureRecord{failure.robot, failure.time_s, failure.reason});
  addExtraField(&report, "replans", mission_->replans());
  const PathMetrics planned = computePathMetrics(plan_.plan.walks);
  JsonWriter first_plan;
  first_plan.beginObject();
  first_plan.key("max_length");
  first_plan.value(planned.max_length);
  first_plan.key("total_length");
  first_plan.value(planned.total_length);
  first_plan.key("runtime_s");
  first_plan.value(plan_runtime_s_);
  first_plan.endObject();
  addExtraJson(&report, "plan", first_plan.str());
  addExtraField(&report, "paths_from", "pose");
  if (params_.min_visits > 1) addExtraField(&report, "requested_min_visits", params_.min_visits);
  const bool startup_failed = gatekeeper_->gate().state() == StartupGate::State::kTimedOut;
  addExtraField(&report, "not_ready", startup_failed ? gatekeeper_->gate().missing() : std::vector<int>());
  addExtraField(&report, "never_heard", startup_failed ? gatekeeper_->gate().unheard() : std::vector<int>());
  addExtraField(&report, "missed_heartbeats", static_cast<long long>(detector_->missedTotal()));

  publishState();
  exit_code_ = report.complete ? 0 : kKernelExitIncomplete;
  try {
    writeFileAtomically(params_.report_file, toJson(report));
    ROS_INFO(
        "kernelNode: %s after %.1f s sim (%.2f s wall), %zu failures, %d replans: max length %d, total %ld, "
        "lower bound %d; report %s",
        report.complete ? "coverage complete" : "coverage INCOMPLETE", sim_time, wall_time, mission_->failures().size(),
        mission_->replans(), report.metrics.max_length, report.metrics.total_length, report.lower_bound,
        params_.report_file.c_str());
  } catch (const std::exception& e) {
    ROS_ERROR("kernelNode: cannot write the report: %s", e.what());
    exit_code_ = kKernelExitReportFailed;
  }
  // STOP to everyone, then give TCPROS time to deliver it before the node (and, required, the launch) ends.
  command_pub_.publish(
      makeCtrlSignal(QuadCtrlSignal::STOP, QuadCtrlSignal::ALL_ROBOTS, mission_->latestPlanId(), {}, ros::Time::now()));
  gatekeeper_->end(ended_by);  // every node of the run exits on it
  shutdown_timer_ = node_.createWallTimer(
      ros::WallDuration(std::max(params_.shutdown_delay, 1e-3)), [](const ros::WallTimerEvent&) { ros::shutdown(); },
      true);
}

}  // namespace swarm_coverage

namespace swarm_coverage {

bool KernelNode::onMissionCommand(MissionCommand::Request& request, MissionCommand::Response& response) {
  using Kind = ParsedMissionCommand::Kind;
  ParsedMissionCommand parsed;
  std::string why;
  response.accepted = false;
  response.plan_id = 0;
  if (done_) {
    why = "the run is over";
  } else if (!parseMissionCommand(request.command, request.robot, params_.robots, &parsed, &why)) {
    // why is set
  } else if (!abort_command_.empty() && parsed.kind != Kind::kReturn && parsed.kind != Kind::kLand) {
    why = "the mission was given up (" + abort_command_ + ")";
  } else if (parsed.kind == Kind::kStart) {
    if (started_ || start_commanded_) {
      why = "already started";
    } else {
      start_commanded_ = true;
      response.accepted = true;
      response.message = "START follows as soon as every robot listens";
    }
  } else if (parsed.kind == Kind::kReplanWithout) {
    if (!started_) {
      why = "not started yet";
    } else if (!mission_->alive(parsed.robot)) {
      why = "robot " + std::to_string(parsed.robot) + " has already failed";
    } else {
      fail(parsed.robot, "left out by the ground station");
      response.accepted = true;
      response.plan_id = mission_->latestPlanId();
      response.message = "robot " + std::to_string(parsed.robot) + " sent STOP; plan " +
                         std::to_string(response.plan_id) + " for the others";
      if (!done_) checkDone();
    }
  } else {
    command_pub_.publish(makeCtrlSignal(ctrlSignalCommand(parsed.kind), QuadCtrlSignal::ALL_ROBOTS,
                                        mission_->latestPlanId(), {}, ros::Time::now()));
    if (parsed.kind == Kind::kReturn || parsed.kind == Kind::kLand) {
      abort_command_ = missionCommandName(parsed.kind);
      abort_at_ = ros::Time::now();
    }
    response.accepted = true;
    response.message = std::string(commandName(ctrlSignalCommand(parsed.kind))) + " sent to every robot";
  }
  if (response.accepted) {
    ROS_INFO("kernelNode: ground station: %s: %s", request.command.c_str(), response.message.c_str());
  } else {
    response.message = why;
    ROS_WARN("kernelNode: refused the ground station's '%s': %s", request.command.c_str(), why.c_str());
  }
  return true;
}

bool KernelNode::missionAbortDone() const {
  const GridMap& map = problem_.graph.map();
  for (int i = 0; i < params_.robots; ++i) {
    const RobotLink& link = links_[static_cast<std::size_t>(i)];
    // A robot out of the mission (failed, or left out by the ground station) that still sends heartbeats obeys the
    // return / land too: the run, whose end stops every node (run_state ENDED), waits for it as well.
    const bool still_heard = detector_->heardWithin(i, ros::Time::now().toSec(), params_.timeout);
    if (!mission_->alive(i) && !still_heard) continue;
    if (!link.has_pose) return false;
    if (abort_command_ == "land") {
      if (link.z > 0.3) return false;
    } else {
      const VertexId home = problem_.starts[static_cast<std::size_t>(i)];
      if (std::hypot(link.x - map.cellCenterX(home), link.y - map.cellCenterY(home)) >= params_.arrival_tolerance)
        return false;
    }
  }
  return true;
}

}  // namespace swarm_coverage
