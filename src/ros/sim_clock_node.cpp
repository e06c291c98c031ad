#include "swarm_coverage/ros/sim_clock_node.h"

#include <rosgraph_msgs/Clock.h>

#include <cmath>

#include "swarm_coverage/ros/intra_process.h"
#include "swarm_coverage/ros/topic_names.h"

namespace swarm_coverage {

SimClockParams SimClockParams::read(const ParameterReader& params) {
  SimClockParams p;
  p.rate_factor = params.optionalDouble("rate_factor", p.rate_factor);
  p.publish_rate = params.optionalDouble("publish_rate", p.publish_rate);
  p.start_time = params.optionalDouble("start_time", p.start_time);
  p.wait_for_run = params.optionalBool("wait_for_run", p.wait_for_run);
  p.robots = params.optionalInt("robots", p.robots);
  p.max_lead = params.optionalDouble("max_lead", p.max_lead);
  p.drop_after = params.optionalDouble("drop_after", p.drop_after);
  requirePositive(p.rate_factor, "rate_factor");
  requirePositive(p.publish_rate, "publish_rate", "[Hz]");
  if (!(p.start_time >= 0.0) || !std::isfinite(p.start_time))
    throw ParameterError("parameter ~start_time must be non-negative [s]");
  if (p.robots < 0) throw ParameterError("parameter ~robots must be >= 0 (0: no leash)");
  requirePositive(p.max_lead, "max_lead", "[s]");
  requirePositive(p.drop_after, "drop_after", "[s]");
  return p;
}

SimClockNode::SimClockNode(ros::NodeHandle node, ros::NodeHandle private_node)
    : params_(SimClockParams::read(ParameterReader(private_node))),
      step_(params_.rate_factor / params_.publish_rate),
      now_(params_.start_time),
      node_(std::move(node)) {
  clock_pub_ = node_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  if (params_.robots > 0) leash_ = std::make_unique<ClockLeash>(params_.robots, params_.max_lead, params_.drop_after);
  running_ = !params_.wait_for_run;
  if (running_ && leash_) leash_->start(now_, ros::WallTime::now().toSec());
  // the start callback may run on a nodelet worker thread before this constructor returns: everything it touches
  // exists already, and the heartbeats (which touch the leash too) are subscribed after it, on the same queue
  lifecycle_ = std::make_unique<RunLifecycle>(node_, "sim_clock", RunLifecycle::EndAction(), [this] {
    if (running_) return;
    running_ = true;
    if (leash_) leash_->start(now_, ros::WallTime::now().toSec());
    ROS_INFO("sim_clock: the run started; the clock runs from %.2f s", now_);
  });
  if (leash_)
    for (int i = 0; i < params_.robots; ++i)
      heartbeat_subs_.push_back(node_.subscribe(heartbeatTopic(i), 100, &SimClockNode::onHeartbeat, this));
  publish();
  timer_ = node_.createWallTimer(ros::WallDuration(1.0 / params_.publish_rate), &SimClockNode::onTick, this);
  ROS_INFO("sim_clock: %.1fx real time, %.3f s steps, %s, %s", params_.rate_factor, step_,
           params_.wait_for_run ? "from the run's start (run_state)" : "from now",
           leash_ ? ("following " + std::to_string(params_.robots) + " robots' heartbeats").c_str() : "no leash");
}

void SimClockNode::onHeartbeat(const Heartbeat& heartbeat) {
  if (heartbeat.robot < 0 || heartbeat.robot >= params_.robots) return;
  leash_->heard(heartbeat.robot, heartbeat.header.stamp.toSec(), ros::WallTime::now().toSec());
}

void SimClockNode::publish() {
  rosgraph_msgs::Clock clock;
  clock.clock = ros::Time(now_);
  publishShared(clock_pub_, clock);
}

void SimClockNode::onTick(const ros::WallTimerEvent& /*event*/) {
  if (running_) {
    double next = now_ + step_;
    if (leash_) {
      const double limit = leash_->limit(ros::WallTime::now().toSec());
      for (int robot : leash_->newlyDropped())
        ROS_WARN("sim_clock: robot %d has sent no heartbeat for %.1f s (wall); the clock no longer waits for it", robot,
                 params_.drop_after);
      if (next > limit) {
        next = std::max(now_, limit);
        ROS_DEBUG_THROTTLE(1.0, "sim_clock: waiting for robot %d at %.2f s", leash_->slowest(), now_);
      }
    }
    now_ = next;
  }
  publish();
}

}  // namespace swarm_coverage
