#include "swarm_coverage/ros/bullet_sim_node.h"

#include <ros/callback_queue.h>
#include <rosgraph_msgs/Clock.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "swarm_coverage/ros/conversions.h"
#include "swarm_coverage/ros/intra_process.h"
#include "swarm_coverage/ros/topic_names.h"
#include "swarm_coverage/sim/controller_gains.h"

namespace swarm_coverage {

namespace {

const char* contactName(ContactKind kind) {
  switch (kind) {
    case ContactKind::kBuilding:
      return "a building";
    case ContactKind::kVehicle:
      return "another vehicle";
    case ContactKind::kGround:
      return "the ground";
  }
  return "something";
}

}  // namespace

BulletSimParams BulletSimParams::read(const ParameterReader& params) {
  BulletSimParams p;
  p.map_file = params.requiredString("map");
  p.robots = params.requiredInt("robots");
  p.starts_text = params.optionalString("starts", "");
  p.z = params.optionalDouble("z", p.z);
  p.z_step = params.optionalDouble("z_step", p.z_step);
  p.building_height = params.optionalDouble("building_height", p.building_height);
  p.gains_file = params.optionalString("gains", "");
  p.physics_hz = params.optionalDouble("physics_hz", p.physics_hz);
  p.pose_rate = params.optionalDouble("pose_rate", p.pose_rate);
  p.rate_factor = params.optionalDouble("rate_factor", p.rate_factor);
  p.sync = params.optionalBool("sync", p.sync);
  p.sync_timeout = params.optionalDouble("sync_timeout", p.sync_timeout);
  p.sync_lag = params.optionalInt("sync_lag", p.sync_lag);
  p.sync_drop_after = params.optionalDouble("sync_drop_after", p.sync_drop_after);
  p.wait_for_run = params.optionalBool("wait_for_run", p.wait_for_run);
  p.start_time = params.optionalDouble("start_time", p.start_time);
  p.images_dir = params.optionalString("images_dir", "");
  p.frame_period_s = params.optionalDouble("frame_period_s", p.frame_period_s);
  p.trail_spacing = params.optionalDouble("trail_spacing", p.trail_spacing);
  p.frame_id = params.optionalString("frame_id", p.frame_id);
  p.seed = params.optionalInt("seed", p.seed);
  p.wind_mean_x = params.optionalDouble("wind_mean_x", p.wind_mean_x);
  p.wind_mean_y = params.optionalDouble("wind_mean_y", p.wind_mean_y);
  p.wind_gust_stddev = params.optionalDouble("wind_gust_stddev", p.wind_gust_stddev);

  if (p.robots < 1) throw ParameterError("parameter ~robots must be at least 1");
  if (!std::isfinite(p.z) || !std::isfinite(p.z_step)) throw ParameterError("parameters ~z and ~z_step must be finite");
  requirePositive(p.building_height, "building_height");
  requirePositive(p.physics_hz, "physics_hz");
  requirePositive(p.pose_rate, "pose_rate");
  if (p.pose_rate > p.physics_hz) throw ParameterError("parameter ~pose_rate must not exceed ~physics_hz");
  requireNonNegative(p.rate_factor, "rate_factor");
  requirePositive(p.sync_timeout, "sync_timeout");
  requirePositive(p.sync_drop_after, "sync_drop_after");
  if (p.sync_lag < 0) throw ParameterError("parameter ~sync_lag must be >= 0");
  requireNonNegative(p.start_time, "start_time");
  requireNonNegative(p.frame_period_s, "frame_period_s");
  if (p.frame_period_s > 0.0 && p.images_dir.empty())
    throw ParameterError("parameter ~frame_period_s needs ~images_dir (the frames go to images_dir/frames)");
  requirePositive(p.trail_spacing, "trail_spacing");
  if (p.seed < 0) throw ParameterError("parameter ~seed must be non-negative");
  requireNonNegative(p.wind_gust_stddev, "wind_gust_stddev");
  if (!std::isfinite(p.wind_mean_x) || !std::isfinite(p.wind_mean_y))
    throw ParameterError("parameters ~wind_mean_x and ~wind_mean_y must be finite");
  return p;
}

namespace {

std::unique_ptr<BulletSimulation> makeSimulation(const BulletSimParams& p) {
  const NavigationGraph graph(loadMapParameter(p.map_file));
  const std::vector<VertexId> starts = resolveStarts(graph, p.starts_text, p.robots);
  SimWorldParams world;
  world.building_height = p.building_height;
  world.physics_rate = p.physics_hz;
  world.seed = static_cast<std::uint64_t>(p.seed);
  world.wind.mean = Eigen::Vector3d(p.wind_mean_x, p.wind_mean_y, 0.0);
  world.wind.gust_stddev = p.wind_gust_stddev;
  world.wind.gust_stddev_z = p.wind_gust_stddev * 0.3;
  world.wind.enabled = p.wind_mean_x != 0.0 || p.wind_mean_y != 0.0 || p.wind_gust_stddev > 0.0;
  try {
    if (!p.gains_file.empty()) world.gains = loadControllerGains(p.gains_file);
  } catch (const std::exception& e) {
    throw ParameterError("~gains: " + std::string(e.what()));
  }
  try {
    return std::make_unique<BulletSimulation>(graph.map(), world, spawnPositions(graph.map(), starts, p.z, p.z_step),
                                              p.trail_spacing);
  } catch (const std::exception& e) {
    throw ParameterError(std::string("cannot place the vehicles: ") + e.what());
  }
}

}  // namespace

BulletSimNode::BulletSimNode(ros::NodeHandle node, ros::NodeHandle private_node)
    : params_(BulletSimParams::read(ParameterReader(private_node))),
      sim_(makeSimulation(params_)),
      stamp_(params_.start_time),
      lock_step_(params_.robots, params_.sync_lag, params_.sync_drop_after),
      node_(std::move(node)) {
  clock_pub_ = node_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  for (int i = 0; i < params_.robots; ++i) {
    pose_pubs_.push_back(node_.advertise<geometry_msgs::PoseStamped>(poseTopic(i), 10));
    target_subs_.push_back(node_.subscribe<geometry_msgs::PoseStamped>(
        targetTopic(i), 10, [this, i](const geometry_msgs::PoseStamped::ConstPtr& target) { onTarget(i, *target); },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
  }
  swarm_poses_pub_ = node_.advertise<SwarmPoses>(kSwarmPosesTopic, 10);
  swarm_targets_sub_ = node_.subscribe(kSwarmTargetsTopic, 10, &BulletSimNode::onSwarmTargets, this,
                                       ros::TransportHints().tcpNoDelay());
  finish_srv_ = node_.advertiseService(kFinishSimService, &BulletSimNode::onFinish, this);
  lifecycle_ = std::make_unique<RunLifecycle>(node_, "bullet_sim");
  const std::string pacing = params_.rate_factor > 0.0
                                 ? "at most " + std::to_string(params_.rate_factor) + "x real time"
                                 : std::string("as fast as possible");
  ROS_INFO("bullet_sim: %d vehicles on %s, physics %.0f Hz, poses and /clock every %.3f s sim, %s, pictures %s",
           params_.robots, params_.map_file.c_str(), params_.physics_hz, 1.0 / params_.pose_rate, pacing.c_str(),
           params_.images_dir.empty() ? "off" : params_.images_dir.c_str());
}

void BulletSimNode::onTarget(int robot, const geometry_msgs::PoseStamped& target) {
  if (!applyTarget(robot, target.pose)) return;
  lock_step_.targetReceived(robot, ros::WallTime::now().toSec());
}

bool BulletSimNode::applyTarget(int robot, const geometry_msgs::Pose& target) {
  geometry_msgs::PoseStamped stamped;
  stamped.pose = target;
  const Eigen::Vector3d p = positionOf(stamped);
  if (!p.allFinite()) {
    ROS_WARN_THROTTLE(1.0, "bullet_sim: ignoring a non-finite target of robot %d", robot);
    return false;
  }
  sim_->setTarget(robot, p, yawOf(stamped));
  return true;
}

void BulletSimNode::onSwarmTargets(const SwarmTargets& targets) {
  if (targets.robots.size() != targets.targets.size()) {
    ROS_WARN_THROTTLE(1.0, "bullet_sim: ignoring a %s message with %zu robots and %zu targets", kSwarmTargetsTopic,
                      targets.robots.size(), targets.targets.size());
    return;
  }
  const double now = ros::WallTime::now().toSec();
  for (std::size_t k = 0; k < targets.robots.size(); ++k) {
    const int robot = targets.robots[k];
    if (robot < 0 || robot >= params_.robots) {
      ROS_WARN_THROTTLE(1.0, "bullet_sim: ignoring a target of robot %d on %s (robots 0..%d)", robot,
                        kSwarmTargetsTopic, params_.robots - 1);
      continue;
    }
    if (applyTarget(robot, targets.targets[k])) lock_step_.targetReceived(robot, now);
  }
}

void BulletSimNode::waitForRun() {
  ros::CallbackQueue* queue = callbackQueue();
  bool waiting_logged = false;
  while (ros::ok() && params_.wait_for_run && !lifecycle_->started()) {
    // Poses at the start time let the quad nodes see their vehicles and take off while the clock stands still.
    publishClockAndPoses();
    queue->callAvailable(ros::WallDuration(0.05));
    if (!waiting_logged) ROS_INFO("bullet_sim: the clock stands until the run starts (run_state)");
    waiting_logged = true;
  }
}

void BulletSimNode::publishClockAndPoses() {
  rosgraph_msgs::Clock clock;
  clock.clock = stamp_;
  publishShared(clock_pub_, clock);
  const bool swarm = swarm_poses_pub_.getNumSubscribers() > 0;
  auto poses = boost::make_shared<SwarmPoses>();
  if (swarm) {
    poses->header.stamp = stamp_;
    poses->header.frame_id = params_.frame_id;
    poses->robots.reserve(static_cast<std::size_t>(params_.robots));
    poses->poses.reserve(static_cast<std::size_t>(params_.robots));
  }
  for (int i = 0; i < params_.robots; ++i) {
    const VehicleState s = sim_->state(i);
    if (s.crashed) continue;
    const std::size_t k = static_cast<std::size_t>(i);
    const bool single = pose_pubs_[k].getNumSubscribers() > 0;
    if (single || swarm) {
      geometry_msgs::PoseStamped pose = toPoseStamped(s.position, s.orientation, params_.frame_id, stamp_);
      if (swarm) {
        poses->robots.push_back(i);
        poses->poses.push_back(pose.pose);
      }
      if (single) publishShared(pose_pubs_[k], std::move(pose));
    }
    lock_step_.posePublished(i);
  }
  if (swarm) swarm_poses_pub_.publish(poses);
}

void BulletSimNode::waitForTargets() {
  ros::CallbackQueue* queue = callbackQueue();
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(params_.sync_timeout);
  while (ros::ok()) {
    bool all = true;
    for (int i = 0; i < params_.robots && all; ++i) {
      if (sim_->state(i).crashed || target_subs_[static_cast<std::size_t>(i)].getNumPublishers() < 1) continue;
      all = !lock_step_.awaiting(i);
    }
    if (all || finished_) return;
    const ros::WallTime now = ros::WallTime::now();
    if (now >= deadline) {
      dropLateRobots();
      return;
    }
    queue->callAvailable(std::min(ros::WallDuration(0.01), deadline - now));
  }
}

void BulletSimNode::dropLateRobots() {
  for (const LockStep::Late& late : lock_step_.timeOut(ros::WallTime::now().toSec())) {
    if (!late.dropped) {
      ROS_WARN_THROTTLE(5.0, "bullet_sim: robot %d did not answer a pose within %.2f s (wall); stepping on", late.robot,
                        params_.sync_timeout);
      continue;
    }
    ROS_WARN(
        "bullet_sim: robot %d has not answered for %.1f s (wall); no longer waiting for it, until it answers "
        "again",
        late.robot, late.silent_s);
  }
}

void BulletSimNode::pace() {
  ros::CallbackQueue* queue = callbackQueue();
  if (!(params_.rate_factor > 0.0)) {
    queue->callAvailable(ros::WallDuration(0));
    return;
  }
  const ros::WallTime due = wall_start_ + ros::WallDuration(sim_->time() / params_.rate_factor);
  do {
    const ros::WallTime now = ros::WallTime::now();
    queue->callAvailable(now < due ? std::min(ros::WallDuration(0.01), due - now) : ros::WallDuration(0));
  } while (ros::ok() && !finished_ && ros::WallTime::now() < due);
}

ros::CallbackQueue* BulletSimNode::callbackQueue() const {
  auto* queue = dynamic_cast<ros::CallbackQueue*>(node_.getCallbackQueue());
  if (queue == nullptr)
    throw std::logic_error("bullet_sim: its NodeHandle's callback queue is not a ros::CallbackQueue");
  return queue;
}

double BulletSimNode::wallElapsed() const {
  if (stepped_wall_time_ >= 0.0) return stepped_wall_time_;
  return stepping_ ? (ros::WallTime::now() - wall_start_).toSec() : 0.0;
}

void BulletSimNode::run() {
  waitForRun();
  lock_step_.forgive();  // the start-up poses need no answer
  wall_start_ = ros::WallTime::now();
  stepping_ = true;
  next_frame_time_ = 0.0;
  const double period = 1.0 / params_.pose_rate;
  ros::CallbackQueue* queue = callbackQueue();
  while (ros::ok()) {
    if (finished_) {
      queue->callAvailable(ros::WallDuration(0.05));
      continue;
    }
    if (params_.frame_period_s > 0.0 && sim_->time() >= next_frame_time_) {
      try {
        sim_->writeFrame(params_.images_dir + "/frames", frame_index_++);
      } catch (const std::exception& e) {
        ROS_WARN_THROTTLE(10.0, "bullet_sim: video frame not written: %s", e.what());
      }
      next_frame_time_ += params_.frame_period_s;
    }
    for (const CollisionEvent& c : sim_->advance(period)) {
      ROS_ERROR("bullet_sim: vehicle %d crashed into %s at t = %.2f s, (%.2f, %.2f, %.2f) m; it stops publishing",
                c.vehicle, contactName(c.kind), c.time, c.position.x(), c.position.y(), c.position.z());
    }
    stamp_ = ros::Time(params_.start_time + sim_->time());
    publishClockAndPoses();
    if (params_.sync) waitForTargets();
    pace();
  }
  if (!pictures_written_) writePictures();
}

void BulletSimNode::writePictures() {
  pictures_written_ = true;
  images_.clear();
  image_error_.clear();
  if (params_.images_dir.empty()) {
    image_error_ = "no ~images_dir";
    return;
  }
  try {
    images_ = sim_->writeImages(params_.images_dir);
    ROS_INFO("bullet_sim: %zu pictures in %s", images_.size(), params_.images_dir.c_str());
  } catch (const std::exception& e) {
    image_error_ = e.what();
    ROS_ERROR("bullet_sim: pictures not written: %s", image_error_.c_str());
  }
}

bool BulletSimNode::onFinish(FinishSim::Request& /*request*/, FinishSim::Response& response) {
  if (!finished_) {
    stepped_wall_time_ = wallElapsed();
    finished_ = true;
    writePictures();
  }
  response.kind = "bullet";
  response.sim_time_s = sim_->time();
  response.wall_time_s = stepped_wall_time_;
  response.real_time_factor = stepped_wall_time_ > 0.0 ? sim_->time() / stepped_wall_time_ : 0.0;
  response.collisions = sim_->collisions();
  for (int i = 0; i < sim_->vehicleCount(); ++i) response.energy_j.push_back(sim_->world().rotorEnergy(i));
  response.images = images_;
  response.error = image_error_;
  ROS_INFO("bullet_sim: finished after %.2f s sim in %.2f s wall (%.1fx real time), %d collisions", response.sim_time_s,
           response.wall_time_s, response.real_time_factor, response.collisions);
  return true;
}

}  // namespace swarm_coverage
