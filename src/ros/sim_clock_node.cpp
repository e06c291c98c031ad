#include "swarm_coverage/ros/sim_clock_node.h"

#include <rosgraph_msgs/Clock.h>

#include <cmath>

#include "swarm_coverage/ros/intra_process.h"

namespace swarm_coverage {

SimClockParams SimClockParams::read(const ParameterReader& params) {
  SimClockParams p;
  p.rate_factor = params.optionalDouble("rate_factor", p.rate_factor);
  p.publish_rate = params.optionalDouble("publish_rate", p.publish_rate);
  p.start_time = params.optionalDouble("start_time", p.start_time);
  requirePositive(p.rate_factor, "rate_factor");
  requirePositive(p.publish_rate, "publish_rate", "[Hz]");
  if (!(p.start_time >= 0.0) || !std::isfinite(p.start_time))
    throw ParameterError("parameter ~start_time must be non-negative [s]");
  return p;
}

SimClockNode::SimClockNode(ros::NodeHandle node, ros::NodeHandle private_node)
    : params_(SimClockParams::read(ParameterReader(private_node))),
      step_(params_.rate_factor / params_.publish_rate),
      now_(params_.start_time),
      node_(std::move(node)) {
  clock_pub_ = node_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  timer_ = node_.createWallTimer(ros::WallDuration(1.0 / params_.publish_rate), &SimClockNode::onTick, this);
  ROS_INFO("sim_clock: %.1fx real time, %.3f s steps", params_.rate_factor, step_);
}

void SimClockNode::onTick(const ros::WallTimerEvent& /*event*/) {
  rosgraph_msgs::Clock clock;
  clock.clock = ros::Time(now_);
  publishShared(clock_pub_, clock);
  now_ += step_;
}

}  // namespace swarm_coverage
