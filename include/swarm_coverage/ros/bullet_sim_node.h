/// @file bullet_sim_node.h
/// The Bullet multirotor simulator as one ROS node (`sim:=bullet`, issue 6 part 4): every vehicle of the run in
/// one SimWorld over the map, the /clock of the run, and the same two topics per vehicle as kinematic_vehicle.
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <memory>
#include <string>
#include <vector>

#include "swarm_coverage/FinishSim.h"
#include "swarm_coverage/SwarmPoses.h"
#include "swarm_coverage/SwarmTargets.h"
#include "swarm_coverage/ros/node_params.h"
#include "swarm_coverage/ros/run_lifecycle.h"
#include "swarm_coverage/sim/bullet_simulation.h"
#include "swarm_coverage/sim/lock_step.h"

namespace swarm_coverage {

/// The service that ends a simulated run (swarm_coverage/FinishSim; the coverage monitor's ~sim_service).
constexpr const char* kFinishSimService = "finish_sim";

/// Parameters (private): ~map, ~robots (required); ~starts (as the quad nodes, see resolveStarts); ~z [m]
/// (1.0) and ~z_step [m] (0.5): vehicle i spawns hovering above starts[i] at z + i z_step, the height
/// robot.launch gives quad node i; ~building_height [m] (10); ~gains (controller gains YAML, e.g.
/// config/controller_gains.yaml; empty = the built-in defaults, which are that file's values); ~physics_hz
/// (500, SimWorld fixed rate, the low end of issue 6's 500-1000 Hz: with 10 vehicles on the city map under the
/// launch 1000 Hz gave a real-time factor of 15-20 against 23-31 at 500 Hz); ~pose_rate [Hz of sim time] (25: /clock
/// and every pose are published once per 1/pose_rate of sim time, the physics running in between; every step is a round
/// trip with the quad nodes, and 50 Hz halved the real-time factor); ~rate_factor (0 = as fast as possible, else sim
/// seconds per wall second, at most); ~sync (true: lock step with the robots: the quad nodes answer every pose with one
/// target; after publishing the poses of a step, wait until every robot that has sent a target at least once (an
/// offline robot is silent until kernelNode's START) and whose target topic still has a publisher has answered all
/// its poses but the last ~sync_lag (1; 0 = wait for the answer to this very step), or ~sync_timeout wall seconds
/// (0.5) have passed. So the coverage nodes see the vehicles at every step however fast the sim runs, with a control
/// delay of about sync_lag pose periods, and with sync_lag >= 1 the physics of the next step overlaps the nodes'
/// answers. When stepping starts, and after a timeout, the missing answers are forgiven (a late answer then counts
/// for a later step). A robot silent for ~sync_drop_after wall seconds (2; its node died) is no longer waited for,
/// so the clock runs on without it; its next target, if any, counts for the latest pose and makes it a member of the
/// lock step again); ~wait_for_run (true: the clock stands at ~start_time, the poses published there every 0.05 s
/// wall so the robots can see them and take off, until the run's gatekeeper (coverage_monitor, kernelNode)
/// publishes STARTED on run_state: every robot has announced itself ready, issue 11; false: it runs at once);
/// ~start_time [s] (1:
/// the first clock value; 0 means "no clock" in ROS); ~images_dir (where the end-of-run pictures go; empty = none);
/// ~frame_period_s [s of sim time] (0 = no video frames; else a top-view frame into images_dir/frames every that
/// often); ~trail_spacing [m] (0.05); ~frame_id ("map"); ~seed (1: wind gusts, off by default); ~wind_mean_x,
/// ~wind_mean_y [m/s] and ~wind_gust_stddev [m/s] (0: no wind when all three are 0).
struct BulletSimParams {
  std::string map_file;
  int robots = 1;
  std::string starts_text;
  double z = 1.0;
  double z_step = 0.5;
  double building_height = 10.0;
  std::string gains_file;
  double physics_hz = 500.0;
  double pose_rate = 25.0;
  double rate_factor = 0.0;
  bool sync = true;
  double sync_timeout = 0.5;
  int sync_lag = 1;
  double sync_drop_after = 2.0;
  bool wait_for_run = true;
  double start_time = 1.0;
  std::string images_dir;
  double frame_period_s = 0.0;
  double trail_spacing = 0.05;
  std::string frame_id = "map";
  int seed = 1;
  double wind_mean_x = 0.0;
  double wind_mean_y = 0.0;
  double wind_gust_stddev = 0.0;

  /// @throw ParameterError for a missing or bad parameter.
  static BulletSimParams read(const ParameterReader& params);
};

/// Topics: publishes /clock (rosgraph_msgs/Clock; run the other nodes with /use_sim_time) and `quad_<i>/pose`
/// (geometry_msgs/PoseStamped: position and attitude of vehicle i, stamped with the clock), subscribes
/// `quad_<i>/target` (PoseStamped: the point vehicle i flies to, yaw from its orientation). Also, for the swarm
/// host nodelet (issue 11, item 5): publishes `swarm_poses` (SwarmPoses: every pose of the step in one message)
/// while it has a subscriber, and takes every entry of a `swarm_targets` message (SwarmTargets) as that robot's
/// target, lock step included: one message each way per step instead of N. Service
/// kFinishSimService (FinishSim): stop, render the pictures, return the statistics. A crashed vehicle is logged
/// (ROS_ERROR), counted, and its pose is no longer published. At shutdown the pictures are rendered if no
/// FinishSim call did it. Exits when the run ends (ENDED on run_state) or the master is gone (RunLifecycle).
///
/// Use from main(): construct, then run() until ROS shuts down (the node drives its own loop: it is the clock).
class BulletSimNode {
 public:
  /// @throw ParameterError for a bad parameter, map, start, gains file, or a spawn point inside a building.
  explicit BulletSimNode(ros::NodeHandle private_node) : BulletSimNode(ros::NodeHandle(), private_node) {}
  /// `node` is the handle of the topics and the service; its callback queue must be a ros::CallbackQueue (the
  /// global one by default, a nodelet's own one in BulletSimNodelet), which run() serves itself.
  BulletSimNode(ros::NodeHandle node, ros::NodeHandle private_node);

  /// Waits for the robots, then steps, publishes and paces until ros::ok() is false; renders the pictures at
  /// the end unless FinishSim did.
  void run();
  int exitCode() const { return exit_code_; }

 private:
  void onTarget(int robot, const geometry_msgs::PoseStamped& target);
  /// Every entry as onTarget (an id out of range is logged and skipped).
  void onSwarmTargets(const SwarmTargets& targets);
  /// Sets robot's target and counts its answer; false for a non-finite target (ignored).
  bool applyTarget(int robot, const geometry_msgs::Pose& target);
  bool onFinish(FinishSim::Request& request, FinishSim::Response& response);
  /// Publishes the clock and poses at the start time until the run starts (~wait_for_run).
  void waitForRun();
  void publishClockAndPoses();
  void waitForTargets();
  void pace();
  /// After a sync timeout: forgives the robots still behind, or stops waiting for those silent for sync_drop_after
  /// (LockStep::timeOut), and logs which.
  void dropLateRobots();
  void writePictures();
  double wallElapsed() const;
  /// The queue of node_'s callbacks, which run() serves. @throw std::logic_error when it is not a ros::CallbackQueue.
  ros::CallbackQueue* callbackQueue() const;

  BulletSimParams params_;
  std::unique_ptr<BulletSimulation> sim_;
  ros::Time stamp_;                  ///< the clock now
  LockStep lock_step_;               ///< ~sync's bookkeeping (wall times in seconds)
  ros::WallTime wall_start_;         ///< when stepping began
  double stepped_wall_time_ = -1.0;  ///< wall time at finish (-1: not finished)
  double next_frame_time_ = 0.0;     ///< [s of sim time]
  int frame_index_ = 0;
  bool stepping_ = false;
  bool finished_ = false;
  bool pictures_written_ = false;
  std::vector<std::string> images_;
  std::string image_error_;
  int exit_code_ = 0;

  ros::NodeHandle node_;
  ros::Publisher clock_pub_;
  std::vector<ros::Publisher> pose_pubs_;
  std::vector<ros::Subscriber> target_subs_;
  ros::Publisher swarm_poses_pub_;
  ros::Subscriber swarm_targets_sub_;
  ros::ServiceServer finish_srv_;
  std::unique_ptr<RunLifecycle> lifecycle_;
};

}  // namespace swarm_coverage
