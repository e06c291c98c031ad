/// @file lock_step.h
/// The lock step of a simulator with the robots' nodes (bullet_sim's ~sync, bullet_sim_node.h), without ROS or
/// clocks: which robots have answered their poses, which are behind, and which have fallen silent. The node
/// passes wall times in; it decides how long to wait and logs what timeOut() reports.
#pragma once

#include <vector>

namespace swarm_coverage {

/// Every pose published to a robot asks for one target back. A robot is a member of the lock step from its
/// first target on (an offline robot is silent until kernelNode's START); the simulator waits while a member
/// owes more than `lag` answers. After a wait times out, a robot behind is forgiven the missing answers (it is
/// waited for again at the next step), unless it has been silent for `drop_after` [s]: then it is no longer a
/// member, until its next target, which counts for the latest pose.
class LockStep {
 public:
  /// What timeOut() did to one robot that was behind.
  struct Late {
    int robot = 0;
    bool dropped = false;   ///< true: no longer waited for; false: this step's missing answers forgiven
    double silent_s = 0.0;  ///< time since its last target [s]
  };

  /// @param lag answers a member may owe without being waited for (>= 0; 0: wait for the answer to this very step)
  /// @param drop_after silence [s] after which a robot is no longer waited for (> 0)
  /// @throw std::invalid_argument for robots < 1, lag < 0 or drop_after not > 0.
  LockStep(int robots, int lag, double drop_after);

  int robotCount() const { return static_cast<int>(poses_sent_.size()); }
  /// A pose of `robot` was published.
  void posePublished(int robot);
  /// A target of `robot` came at time `now` [s]. Its first (or first after a drop) answers the latest pose.
  void targetReceived(int robot, double now);
  /// Whether `robot` has sent a target and not been dropped since.
  bool member(int robot) const;
  /// Whether the lock step waits for `robot`: a member owing more than `lag` answers.
  bool awaiting(int robot) const;
  /// Counts every missing answer but the last `lag` ones as received (e.g. the start-up poses need no answer).
  void forgive();
  /// A wait timed out at `now` [s]: every member still awaited is forgiven this step's answers, or dropped when
  /// silent for at least drop_after. Returns what happened to each, in robot order.
  std::vector<Late> timeOut(double now);

 private:
  void check(int robot) const;

  int lag_;
  double drop_after_;
  std::vector<long> poses_sent_;        ///< per robot: poses published
  std::vector<long> targets_received_;  ///< per robot: targets received, plus the forgiven ones
  std::vector<bool> member_;            ///< per robot: it answers (only those are waited for)
  std::vector<double> last_answer_;     ///< per robot: when its last target came [s]
};

}  // namespace swarm_coverage
