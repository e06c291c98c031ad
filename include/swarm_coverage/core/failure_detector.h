/// @file failure_detector.h
/// Robot failure detection on heartbeats (issue 11 item 4), without ROS or clocks: kernelNode declares a robot
/// failed with it (the thesis's offline network, ch. 4, never handled failures).
///
/// The heartbeat is defined on what a robot SENDS, not on how often the network delivers it: every robot sends
/// `quad_<i>/heartbeat` from a timer of its own ROS clock, each message carrying its sequence number (1, 2, ...)
/// and its send time (the robot's ROS time then). A robot is failed when BOTH
///  - its newest heartbeat was sent more than `timeout_s` of ROS time ago (judged on the robot's own stamp, so a
///    message that queued in the network is no silence), and
///  - nothing came from it for more than `min_wall_silence_s` of *listening* wall time: wall time during which the
///    detector itself was running. A detector that got no CPU for a while (the caller's checks came late) credits
///    at most `max_credited_gap_s` per check, so its own stall is never taken for the robot's silence.
/// This is sound when the sim clock cannot run far ahead of the robots: bullet_sim lock-steps with them, and
/// sim_clock follows their heartbeats (ClockLeash, sim/clock_leash.h), so a live but starved robot makes the clock
/// wait instead of falling `timeout_s` behind it. A killed robot is let go by the clock after its wall-clock limit
/// and is then declared failed here. On wall time (field runs) the first rule alone would do.
#pragma once

#include <cstdint>
#include <vector>

namespace swarm_coverage {

/// Thresholds of FailureDetector.
struct FailureDetectorParams {
  double timeout_s = 5.0;            ///< [s of ROS time] since the newest heartbeat's send stamp (> 0)
  double min_wall_silence_s = 1.0;   ///< [s wall, listening time] with nothing received (>= 0)
  double max_credited_gap_s = 0.25;  ///< [s wall] at most this much listening time per check() (> 0)
};

/// One robot's heartbeat record, for the report and the logs.
struct HeartbeatStatistics {
  long heard = 0;   ///< heartbeats received
  long missed = 0;  ///< sequence numbers skipped (lost, or dropped by a full queue)
  long stale = 0;   ///< received out of order or repeated (ignored)
};

/// Judges `robots` robots from start() on; check() returns the robots newly declared failed.
class FailureDetector {
 public:
  /// @throw std::invalid_argument for robots < 1 or bad params.
  FailureDetector(int robots, const FailureDetectorParams& params);

  /// The run starts at `now_s` [ROS time] and `wall_s`: every robot counts as heard then (the startup gate has just
  /// seen all of them ready). Before start() heartbeats are recorded but nobody is judged.
  void start(double now_s, double wall_s);
  bool started() const { return started_; }

  /// A heartbeat of `robot`: sequence number `seq` (a robot process counts 1, 2, ...), sent at `sent_s` [its ROS
  /// time; <= 0: unknown, taken as `now_s`], received at `now_s` [the detector's ROS time] and `wall_s`. A stamp
  /// ahead of `now_s` counts as `now_s`. A seq not above the last one is stale and ignored, unless it is 1 (the
  /// robot's node restarted). Heartbeats of a failed or removed robot are recorded too (heardWithin()), but it stays
  /// failed.
  /// @throw std::out_of_range for a robot outside 0..robots-1.
  void heard(int robot, std::uint32_t seq, double sent_s, double now_s, double wall_s);

  /// Judges every robot still watched at `now_s` [ROS time], `wall_s`; returns those newly failed, in id order.
  std::vector<int> check(double now_s, double wall_s);

  /// Stops watching `robot` (failed for another reason, left out): it is never returned by check() again. Its
  /// heartbeats are still recorded (heardWithin()).
  void remove(int robot);
  /// True while `robot` is watched (started or not, not failed, not removed).
  bool watched(int robot) const;
  /// Whether check() judges the watched `robot` now (default true). A robot with nothing to do (done with its
  /// plan) is not judged but stays watched: once it is judged again (a replan gave it work), its silence counts from
  /// its newest heartbeat, so one that died meanwhile is declared failed at the next check().
  void setJudged(int robot, bool judged);
  bool judged(int robot) const;
  /// True when a heartbeat of `robot` was sent at most `within_s` [s of ROS time] before `now_s`, watched or not
  /// (false if none came yet).
  bool heardWithin(int robot, double now_s, double within_s) const;
  /// ROS-time silence of `robot` at `now_s` [s]: now_s minus its newest send stamp (0 before start()).
  double silence(int robot, double now_s) const;
  /// Listening wall time since `robot` was last heard [s].
  double wallSilence(int robot) const;
  const HeartbeatStatistics& statistics(int robot) const;
  /// Sum of missed heartbeats over all robots.
  long missedTotal() const;
  int robotCount() const { return static_cast<int>(robots_.size()); }
  const FailureDetectorParams& params() const { return params_; }

 private:
  struct Robot {
    bool watched = true;
    bool judged = true;
    bool heard_any = false;
    std::uint32_t last_seq = 0;
    double last_sent_s = 0.0;        ///< newest send stamp [ROS time] (start() counts as one)
    double heard_sent_s = 0.0;       ///< newest send stamp of a heartbeat really received [ROS time]
    double listened_at_heard = 0.0;  ///< listened_ when last heard [s]
    HeartbeatStatistics stats;
  };
  Robot& robot(int i);
  const Robot& robot(int i) const;

  FailureDetectorParams params_;
  std::vector<Robot> robots_;
  bool started_ = false;
  double listened_ = 0.0;  ///< listening wall time since start() [s]
  double last_check_wall_ = 0.0;
};

}  // namespace swarm_coverage
