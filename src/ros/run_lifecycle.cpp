#include "swarm_coverage/ros/run_lifecycle.h"

#include <signal.h>
#include <unistd.h>

#include <csignal>

#include "swarm_coverage/ros/topic_names.h"

namespace swarm_coverage {

namespace {

/// [s wall] between two polls of a robot's readiness or of the startup gate.
constexpr double kPollPeriod = 0.1;

extern "C" void onInterrupt(int /*signal*/) {
  static volatile std::sig_atomic_t armed = 0;
  if (!armed) {
    armed = 1;
    alarm(kInterruptDeadlineS);  // async-signal-safe; SIGALRM's default action ends the process
  }
  ros::requestShutdown();  // what roscpp's own SIGINT handler does
}

}  // namespace

void installInterruptDeadline() {
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
}

RunLifecycle::RunLifecycle(ros::NodeHandle node, const std::string& who, EndAction on_end,
                           std::function<void()> on_started)
    : who_(who), on_end_(std::move(on_end)), on_started_(std::move(on_started)), node_(node) {
  state_sub_ = node_.subscribe(kRunStateTopic, 10, &RunLifecycle::onRunState, this);
  master_timer_ = node_.createWallTimer(ros::WallDuration(kMasterCheckPeriod), &RunLifecycle::onMasterCheck, this);
}

void RunLifecycle::onRunState(const RunState& state) {
  if (state.state == RunState::STARTED || state.state == RunState::ENDED) {
    if (!started_) {
      started_ = true;
      if (on_started_) on_started_();
    }
  }
  if (state.state == RunState::ENDED) end("the run ended (" + state.ended_by + ")");
}

void RunLifecycle::onMasterCheck(const ros::WallTimerEvent& /*event*/) {
  if (ended_) return;
  failed_checks_ = ros::master::check() ? 0 : failed_checks_ + 1;
  if (failed_checks_ >= kMasterChecksToFail) end("the ROS master does not answer");
}

void RunLifecycle::end(const std::string& why) {
  if (ended_) return;
  ended_ = true;
  ROS_INFO("%s: %s; exiting", who_.c_str(), why.c_str());
  if (on_end_)
    on_end_(why);
  else
    ros::shutdown();
}

RunGatekeeper::RunGatekeeper(ros::NodeHandle node, int robots, double startup_timeout_s, GateCallback on_gate,
                             HeartbeatCallback on_heartbeat)
    : gate_(robots, startup_timeout_s, ros::WallTime::now().toSec()),
      on_gate_(std::move(on_gate)),
      on_heartbeat_(std::move(on_heartbeat)),
      node_(node) {
  const bool latch = true;
  state_pub_ = node_.advertise<RunState>(kRunStateTopic, 10, latch);
  publish(RunState::WAITING, "");
  for (int i = 0; i < robots; ++i)
    heartbeat_subs_.push_back(node_.subscribe(heartbeatTopic(i), 100, &RunGatekeeper::onHeartbeat, this));
  poll_timer_ = node_.createWallTimer(ros::WallDuration(kPollPeriod), &RunGatekeeper::onPoll, this);
}

void RunGatekeeper::onHeartbeat(const Heartbeat& heartbeat) {
  if (heartbeat.robot < 0 || heartbeat.robot >= gate_.robotCount()) {
    ROS_WARN_THROTTLE(5.0, "ignoring a heartbeat of robot %d (the run has %d robots)", heartbeat.robot,
                      gate_.robotCount());
    return;
  }
  if (heartbeat.ready)
    gate_.announce(heartbeat.robot);
  else
    gate_.hear(heartbeat.robot);
  if (on_heartbeat_) on_heartbeat_(heartbeat);
}

void RunGatekeeper::onPoll(const ros::WallTimerEvent& /*event*/) {
  const StartupGate::State state = gate_.poll(ros::WallTime::now().toSec());
  if (state == StartupGate::State::kWaiting) {
    ROS_INFO_THROTTLE(5.0, "waiting for the robots: %d of %d ready", gate_.readyCount(), gate_.robotCount());
    return;
  }
  poll_timer_.stop();
  if (state == StartupGate::State::kOpen) {
    ROS_INFO("all %d robots ready: the run starts", gate_.robotCount());
    publish(RunState::STARTED, "");
  }
  if (on_gate_) on_gate_(state);
}

void RunGatekeeper::end(const std::string& ended_by) {
  if (ended_) return;
  ended_ = true;
  poll_timer_.stop();
  publish(RunState::ENDED, ended_by);
}

void RunGatekeeper::stopListening() {
  for (ros::Subscriber& sub : heartbeat_subs_) sub.shutdown();
}

void RunGatekeeper::publish(std::uint8_t state, const std::string& ended_by) {
  RunState message;
  message.header.stamp = ros::Time::now();
  message.state = state;
  message.ended_by = ended_by;
  if (state == RunState::ENDED && gate_.state() == StartupGate::State::kTimedOut)
    for (int robot : gate_.missing()) message.not_ready.push_back(robot);
  state_pub_.publish(message);
}

RobotHeartbeat::RobotHeartbeat(ros::NodeHandle node, int robot, double period_s, std::function<bool()> is_up,
                               std::function<bool()> is_ready, std::function<std::uint32_t()> plan_id)
    : robot_(robot),
      period_s_(period_s),
      is_up_(std::move(is_up)),
      is_ready_(std::move(is_ready)),
      plan_id_(std::move(plan_id)),
      node_(node) {
  const bool latch = true;
  pub_ = node_.advertise<Heartbeat>(heartbeatTopic(robot_), 10, latch);
  poll_timer_ = node_.createWallTimer(ros::WallDuration(kPollPeriod), &RobotHeartbeat::onPoll, this);
}

void RobotHeartbeat::onPoll(const ros::WallTimerEvent& /*event*/) {
  if (!up_) {
    if (!is_up_()) return;
    up_ = true;
    beat_timer_ = node_.createTimer(ros::Duration(period_s_), [this](const ros::TimerEvent&) { beat(); });
    // a quarter of the period: a beat is due at most period_s * 1.25 of wall time after the last one
    wall_beat_timer_ = node_.createWallTimer(ros::WallDuration(period_s_ / 4.0), [this](const ros::WallTimerEvent&) {
      if ((ros::WallTime::now() - last_beat_wall_).toSec() >= period_s_) beat();
    });
    beat();
  }
  if (ready_ || !is_ready_()) return;
  ready_ = true;
  poll_timer_.stop();
  ROS_INFO("robot %d: ready (connected, first pose in)", robot_);
  beat();
}

void RobotHeartbeat::beatNow() {
  if (up_) beat();
}

void RobotHeartbeat::beat() {
  Heartbeat message;
  message.header.stamp = ros::Time::now();
  message.robot = robot_;
  message.seq = ++seq_;
  message.ready = ready_;
  message.plan_id = plan_id_ ? plan_id_() : 0u;
  last_beat_wall_ = ros::WallTime::now();
  pub_.publish(message);
}

}  // namespace swarm_coverage
