#include "swarm_coverage/ros/coverage_monitor_node.h"

#include <std_msgs/Float32.h>
#include <std_msgs/UInt32.h>

#include <algorithm>
#include <cmath>

#include "swarm_coverage/core/atomic_file.h"
#include "swarm_coverage/online/online_lower_bound.h"
#include "swarm_coverage/ros/conversions.h"
#include "swarm_coverage/ros/intra_process.h"
#include "swarm_coverage/ros/mission_command.h"
#include "swarm_coverage/ros/offline_network.h"
#include "swarm_coverage/ros/sim_report.h"
#include "swarm_coverage/ros/topic_names.h"

namespace swarm_coverage {

CoverageMonitorParams CoverageMonitorParams::read(const ParameterReader& params) {
  CoverageMonitorParams p;
  p.map_file = params.requiredString("map");
  p.robots = params.requiredInt("robots");
  p.report_file = params.requiredString("report");
  p.starts_text = params.optionalString("starts", "");
  p.min_visits = params.optionalInt("min_visits", p.min_visits);
  p.algorithm = params.optionalString("algorithm", p.algorithm);
  p.timeout = params.optionalDouble("timeout", p.timeout);
  p.arrival_tolerance = params.optionalDouble("arrival_tolerance", p.arrival_tolerance);
  p.arrival_timeout = params.optionalDouble("arrival_timeout", p.arrival_timeout);
  p.publish_rate = params.optionalDouble("publish_rate", p.publish_rate);
  p.swarm_poses = params.optionalBool("swarm_poses", p.swarm_poses);
  p.sim_kind = params.optionalString("sim_kind", p.sim_kind);
  p.frame_id = params.optionalString("frame_id", p.frame_id);
  p.allow_unreachable = params.optionalBool("allow_unreachable", p.allow_unreachable);
  p.sim_service = params.optionalString("sim_service", "");
  p.startup_timeout = params.optionalDouble("startup_timeout", p.startup_timeout);
  requirePositive(p.startup_timeout, "startup_timeout", "[s]");
  if (p.report_file.empty()) throw ParameterError("parameter ~report must name the result JSON file");
  if (p.min_visits < 1) throw ParameterError("parameter ~min_visits must be at least 1");
  if (!(p.timeout >= 0.0)) throw ParameterError("parameter ~timeout must be >= 0 [s] (0: none)");
  if (!(p.arrival_tolerance > 0.0)) throw ParameterError("parameter ~arrival_tolerance must be positive [m]");
  if (!(p.arrival_timeout >= 0.0)) throw ParameterError("parameter ~arrival_timeout must be >= 0 [s]");
  if (!(p.publish_rate > 0.0)) throw ParameterError("parameter ~publish_rate must be positive [Hz]");
  return p;
}

CoverageMonitorNode::CoverageMonitorNode(ros::NodeHandle node, ros::NodeHandle private_node)
    : params_(CoverageMonitorParams::read(ParameterReader(private_node))),
      problem_(loadCoverageProblemParameters(params_.map_file, params_.starts_text, params_.robots,
                                             params_.allow_unreachable)),
      tracker_(std::make_unique<CoverageTracker>(problem_.graph, problem_.starts, params_.min_visits)),
      has_pose_(static_cast<std::size_t>(params_.robots), false),
      poses_(static_cast<std::size_t>(params_.robots)),
      flown_(static_cast<std::size_t>(params_.robots)),
      wall_start_(ros::WallTime::now()),
      left_out_(static_cast<std::size_t>(params_.robots), false),
      node_(std::move(node)) {
  const bool latch = true;
  coverage_pub_ = node_.advertise<std_msgs::Float32>(kCoverageTopic, 1, latch);
  count_map_pub_ = node_.advertise<nav_msgs::OccupancyGrid>(kCountMapTopic, 1, latch);
  for (int i = 0; i < params_.robots; ++i) {
    trail_pubs_.push_back(node_.advertise<nav_msgs::Path>(trailTopic(i), 1, latch));
    if (!params_.swarm_poses) {
      pose_subs_.push_back(node_.subscribe<geometry_msgs::PoseStamped>(
          poseTopic(i), 10, [this, i](const geometry_msgs::PoseStamped::ConstPtr& pose) { onPose(i, *pose); }));
      noteSubscriber(node_, poseTopic(i));
    }
    vehicle_state_subs_.push_back(node_.subscribe<FieldVehicleState>(
        "quad_" + std::to_string(i) + "/state", 10,
        [this, i](const FieldVehicleState::ConstPtr& state) { onVehicleState(i, *state); }));
  }
  if (params_.swarm_poses)
    pose_subs_.push_back(node_.subscribe(kSwarmPosesTopic, 10, &CoverageMonitorNode::onSwarmPoses, this));
  lost_.assign(static_cast<std::size_t>(params_.robots), false);
  dropped_updates_.assign(static_cast<std::size_t>(params_.robots), -1);
  for (int i = 0; i < params_.robots; ++i)
    dropped_subs_.push_back(node_.subscribe<std_msgs::UInt32>(
        droppedUpdatesTopic(i), 10, [this, i](const std_msgs::UInt32::ConstPtr& count) {
          dropped_updates_[static_cast<std::size_t>(i)] = static_cast<int>(count->data);
        }));
  update_sub_ =
      node_.subscribe(kUpdateTopic, 10000, &CoverageMonitorNode::onUpdate, this, ros::TransportHints().tcpNoDelay());
  noteSubscriber(node_, kUpdateTopic);
  timer_ = node_.createTimer(ros::Duration(1.0 / params_.publish_rate), &CoverageMonitorNode::onTimer, this);
  ctrl_pub_ = node_.advertise<QuadCtrlSignal>(kCtrlSignalTopic, 10);
  command_service_ = node_.advertiseService(kMissionCommandService, &CoverageMonitorNode::onMissionCommand, this);
  publishState();
  gatekeeper_ = std::make_unique<RunGatekeeper>(node_, params_.robots, params_.startup_timeout,
                                                [this](StartupGate::State state) { onGate(state); });
  ROS_INFO("coverage_monitor: %d robots on %s (%d free cells), min visits %d, report %s", params_.robots,
           params_.map_file.c_str(), problem_.graph.vertexCount(), params_.min_visits, params_.report_file.c_str());
}

void CoverageMonitorNode::onGate(StartupGate::State state) {
  if (done_) return;
  if (state == StartupGate::State::kOpen) {
    run_started_ = true;
    start_time_ = ros::Time::now();  // zero when no clock has come yet: elapsed() takes the first one
    wall_start_ = ros::WallTime::now();
    gatekeeper_->stopListening();  // online, the heartbeats serve the gate only
    return;
  }
  std::string missing;
  for (int robot : gatekeeper_->gate().missing()) missing += (missing.empty() ? "" : ", ") + std::to_string(robot);
  ROS_ERROR("coverage_monitor: %d of %d robots not ready after %.0f s (wall): %s; the run ends",
            static_cast<int>(gatekeeper_->gate().missing().size()), params_.robots, params_.startup_timeout,
            missing.c_str());
  startup_timed_out_ = true;
  finish(false);
}

double CoverageMonitorNode::elapsed() {
  if (!run_started_) return 0.0;
  const ros::Time now = ros::Time::now();
  if (now.isZero()) return 0.0;
  if (start_time_.isZero()) start_time_ = now;
  return (now - start_time_).toSec();
}

void CoverageMonitorNode::onUpdate(const CountUpdateStamped& message) {
  if (done_) return;
  elapsed();
  std::string why;
  if (tracker_->add(fromMessage(message), &why) == CoverageTracker::Outcome::kRejected)
    ROS_WARN("coverage_monitor: rejected an update: %s", why.c_str());
  dirty_ = true;
  checkDone();
}

void CoverageMonitorNode::onPose(int robot, const geometry_msgs::PoseStamped& pose) {
  if (done_) return;
  poses_[static_cast<std::size_t>(robot)] = pose;
  has_pose_[static_cast<std::size_t>(robot)] = true;
  const Eigen::Vector3d position = positionOf(pose);
  flown_[static_cast<std::size_t>(robot)].add(position.x(), position.y(), position.z());
  if (tracker_->complete()) checkDone();
}

void CoverageMonitorNode::onSwarmPoses(const SwarmPoses& poses) {
  if (poses.robots.size() != poses.poses.size()) return;
  geometry_msgs::PoseStamped pose;
  pose.header = poses.header;
  for (std::size_t k = 0; k < poses.robots.size(); ++k) {
    if (poses.robots[k] < 0 || poses.robots[k] >= params_.robots) continue;
    pose.pose = poses.poses[k];
    onPose(poses.robots[k], pose);
  }
}

void CoverageMonitorNode::onVehicleState(int robot, const FieldVehicleState& state) {
  const auto r = static_cast<std::size_t>(robot);
  if (done_ || lost_[r]) return;
  if (!state.in_plan) {
    lost_[r] = true;
    ROS_WARN("coverage_monitor: robot %d's vehicle is out of the plan (quad_%d/state: %s); not waiting for it", robot,
             robot, state.last_error.empty() ? "link lost" : state.last_error.c_str());
  }
}

void CoverageMonitorNode::onTimer(const ros::TimerEvent& /*event*/) {
  if (done_ || !run_started_) return;
  if (dirty_) publishState();
  checkDone();  // the arrival timeout
  if (done_) return;
  if (!abort_command_.empty() && (missionAbortDone() || elapsed() - abort_at_ > params_.arrival_timeout)) {
    ROS_INFO("coverage_monitor: run ended by the ground station's %s", abort_command_.c_str());
    finish(false);
    return;
  }
  if (params_.timeout > 0.0 && elapsed() > params_.timeout) {
    ROS_ERROR("coverage_monitor: timeout after %.1f s with %d of %d cells covered", params_.timeout,
              tracker_->coveredCount(), problem_.graph.vertexCount());
    finish(true);
  }
}

void CoverageMonitorNode::publishState() {
  const ros::Time now = ros::Time::now();
  std_msgs::Float32 coverage;
  coverage.data = static_cast<float>(tracker_->coverageFraction());
  coverage_pub_.publish(coverage);
  count_map_pub_.publish(
      countsToOccupancyGrid(problem_.graph.map(), tracker_->visits(), params_.min_visits, params_.frame_id, now));
  for (int i = 0; i < params_.robots; ++i) {
    const auto r = static_cast<std::size_t>(i);
    const double z = has_pose_[r] ? poses_[r].pose.position.z : 0.0;
    trail_pubs_[r].publish(toPathMessage(problem_.graph.map(), tracker_->paths()[r], z, params_.frame_id, now));
  }
  dirty_ = false;
}

bool CoverageMonitorNode::arrived(int robot) const {
  const auto r = static_cast<std::size_t>(robot);
  const Path& path = tracker_->paths()[r];
  if (path.size() == 1) return true;  // never moved: its start counts, wherever the vehicle is
  if (!has_pose_[r]) return false;
  const GridMap& map = problem_.graph.map();
  const double dx = poses_[r].pose.position.x - map.cellCenterX(path.back());
  const double dy = poses_[r].pose.position.y - map.cellCenterY(path.back());
  return std::hypot(dx, dy) < params_.arrival_tolerance;
}

bool CoverageMonitorNode::allArrived() const {
  for (int i = 0; i < params_.robots; ++i)
    if (!left_out_[static_cast<std::size_t>(i)] && !lost_[static_cast<std::size_t>(i)] && !arrived(i)) return false;
  return true;
}

void CoverageMonitorNode::checkDone() {
  if (done_ || !tracker_->complete() || !abort_command_.empty()) return;
  if (counts_complete_at_ < 0.0) counts_complete_at_ = elapsed();
  if (allArrived()) {
    finish(false);
  } else if (elapsed() - counts_complete_at_ > params_.arrival_timeout) {
    ROS_WARN("coverage_monitor: counts complete but not every robot reached its last vertex within %.1f s",
             params_.arrival_timeout);
    finish(false);
  }
}

void CoverageMonitorNode::finish(bool timed_out) {
  done_ = true;
  const double sim_time = elapsed();
  const double wall_time = run_started_ ? (ros::WallTime::now() - wall_start_).toSec() : 0.0;
  std::vector<RobotResult> robots;
  std::vector<int> not_arrived;  // the robots whose last move was dropped
  for (int i = 0; i < params_.robots; ++i) {
    const auto r = static_cast<std::size_t>(i);
    Path path = tracker_->paths()[r];
    if (abort_command_.empty() && !arrived(i)) {
      path.pop_back();
      if (!lost_[r] && !left_out_[r]) not_arrived.push_back(i);
    }
    robots.push_back(RobotResult{i, problem_.starts[r], path});
    robots.back().distance_m = flown_[r].metres();
  }
  CoverageReport report =
      makeCoverageReport(problem_.graph, params_.map_file, params_.algorithm, std::move(robots), params_.min_visits);
  report.completion_time_s = counts_complete_at_;  // -1 (not written) when the counts never became complete
  report.lower_bound = onlineLowerBound(problem_.graph, problem_.starts, params_.min_visits);
  report.lower_bound_kind = kOnlineLowerBoundKind;
  report.runtime_s = wall_time;
  if (params_.allow_unreachable) addUnreachableCells(&report, problem_.unreachable_cells);
  addSimulatorToReport(params_.sim_service, OwnSimFigures{params_.sim_kind, sim_time, wall_time}, "coverage_monitor",
                       &report);
  std::string ended_by = timed_out ? "timeout" : not_arrived.empty() ? "coverage" : "arrival_timeout";
  if (!timed_out && !abort_command_.empty()) ended_by = abort_command_;
  if (startup_timed_out_) ended_by = "startup_timeout";
  report.ended_by = ended_by;
  std::vector<int> left_out;
  for (int i = 0; i < params_.robots; ++i)
    if (left_out_[static_cast<std::size_t>(i)]) left_out.push_back(i);
  addExtraField(&report, "left_out", left_out);
  addExtraField(&report, "not_arrived", not_arrived);
  addExtraField(&report, "not_ready", startup_timed_out_ ? gatekeeper_->gate().missing() : std::vector<int>());
  addExtraField(&report, "never_heard", startup_timed_out_ ? gatekeeper_->gate().unheard() : std::vector<int>());
  addExtraField(&report, "rejected_updates", tracker_->rejectedCount());
  addExtraField(&report, "duplicate_updates", tracker_->duplicateCount());
  if (std::any_of(dropped_updates_.begin(), dropped_updates_.end(), [](int n) { return n >= 0; }))
    addExtraField(&report, "dropped_updates", dropped_updates_);
  publishState();
  exit_code_ = report.complete ? 0 : kExitTimeout;
  try {
    writeFileAtomically(params_.report_file, toJson(report));
    ROS_INFO(
        "coverage_monitor: %s after %.1f s sim (%.2f s wall): max length %d, total %ld, lower bound %d; "
        "report %s",
        report.complete ? "coverage complete" : ended_by.c_str(), sim_time, wall_time, report.metrics.max_length,
        report.metrics.total_length, report.lower_bound, params_.report_file.c_str());
  } catch (const std::exception& e) {
    ROS_ERROR("coverage_monitor: cannot write the report: %s", e.what());
    exit_code_ = kExitReportFailed;
  }
  gatekeeper_->end(ended_by);  // every node of the run exits on it
  shutdown_timer_ = node_.createWallTimer(
      ros::WallDuration(0.5), [](const ros::WallTimerEvent&) { ros::shutdown(); }, true);
}

}  // namespace swarm_coverage

namespace swarm_coverage {

bool CoverageMonitorNode::onMissionCommand(MissionCommand::Request& request, MissionCommand::Response& response) {
  ParsedMissionCommand parsed;
  std::string why;
  response.plan_id = 0;
  if (done_) {
    why = "the run is over";
  } else if (parseMissionCommand(request.command, request.robot, params_.robots, &parsed, &why)) {
    using Kind = ParsedMissionCommand::Kind;
    if (!abort_command_.empty() && parsed.kind != Kind::kReturn && parsed.kind != Kind::kLand) {
      why = "the mission was given up (" + abort_command_ + ")";
    } else {
      const int robot = parsed.kind == Kind::kReplanWithout ? parsed.robot : int{QuadCtrlSignal::ALL_ROBOTS};
      ctrl_pub_.publish(makeCtrlSignal(ctrlSignalCommand(parsed.kind), robot, 0u, Path(), ros::Time::now()));
      if (parsed.kind == Kind::kReplanWithout) left_out_[static_cast<std::size_t>(parsed.robot)] = true;
      if (parsed.kind == Kind::kReturn || parsed.kind == Kind::kLand) {
        abort_command_ = missionCommandName(parsed.kind);
        abort_at_ = elapsed();
      }
      response.accepted = true;
      response.message =
          std::string(commandName(ctrlSignalCommand(parsed.kind))) + " sent to " +
          (robot == QuadCtrlSignal::ALL_ROBOTS ? std::string("every robot") : "robot " + std::to_string(robot));
      ROS_INFO("coverage_monitor: ground station: %s: %s", request.command.c_str(), response.message.c_str());
      return true;
    }
  }
  response.accepted = false;
  response.message = why;
  ROS_WARN("coverage_monitor: refused the ground station's '%s': %s", request.command.c_str(), why.c_str());
  return true;
}

bool CoverageMonitorNode::missionAbortDone() const {
  const GridMap& map = problem_.graph.map();
  for (int i = 0; i < params_.robots; ++i) {
    const auto r = static_cast<std::size_t>(i);
    if (!has_pose_[r]) return false;
    const auto& p = poses_[r].pose.position;
    if (abort_command_ == "land") {
      if (p.z > 0.3) return false;
    } else if (std::hypot(p.x - map.cellCenterX(problem_.starts[r]), p.y - map.cellCenterY(problem_.starts[r])) >=
               params_.arrival_tolerance) {
      return false;
    }
  }
  return true;
}

}  // namespace swarm_coverage
