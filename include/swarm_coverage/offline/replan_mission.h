/// @file replan_mission.h
/// The bookkeeping of an offline run without ROS (kernelNode is a thin layer over it): every robot's current plan
/// and plan_id, the vertices it has been seen to reach, completions, failures and the replans they cause.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/offline/shortest_path_source.h"

namespace swarm_coverage {

/// An offline coverage run with robot failures (issue 5; the thesis's kernelNode assumed none).
///
/// Robot i starts with plan walks[i] (plan_id 1) and flown path {starts[i]}. advance(i) records that i reached
/// nextVertex(i) (the flown path grows by it). A robot is done with its plan when it reported completion
/// (reportCompleted with the current plan_id) and reached the plan's last vertex, or when acceptCompletion()
/// forces it. fail(i) removes i and, if some free vertex is on no flown path, replans (replanWalks) those
/// vertices among the alive robots from the last vertex each reached, back to its start: every alive robot gets
/// the new plan_id (one counter for the run) and a reset progress. update() ends the run: when every alive robot
/// is done, coverage is complete if no free vertex is missing; otherwise the missing vertices (poses that were
/// not seen) are replanned, up to `max_replans` replans in total.
class ReplanningMission {
 public:
  /// How the run stands.
  enum class Status { kRunning, kComplete, kNoRobotsLeft, kReplanLimit };

  /// One failure.
  struct Failure {
    int robot = 0;
    double time_s = 0.0;  ///< as passed to fail() [s]
    std::string reason;
  };

  /// @param graph must outlive the mission; walks[i] must start at starts[i] (the first plan).
  /// @throw std::invalid_argument for no robots, sizes that differ, a walk that is not a walk of `graph` or does
  /// not start at its robot's start, or max_replans < 0.
  ReplanningMission(const NavigationGraph& graph, std::vector<VertexId> starts, std::vector<Path> walks,
                    int max_replans);
  ~ReplanningMission();

  int robotCount() const { return static_cast<int>(robots_.size()); }
  bool alive(int robot) const { return at(robot).alive; }
  bool done(int robot) const { return at(robot).done; }
  bool reported(int robot) const { return at(robot).reported; }
  /// plan_id of the robot's current plan (1 = the first plan, then each replan's id).
  std::uint32_t planId(int robot) const { return at(robot).plan_id; }
  /// True when the current plan came from a replan (send REPLAN rather than START).
  bool replanned(int robot) const { return at(robot).plan_id > 1; }
  const Path& plan(int robot) const { return at(robot).plan; }
  /// Index into plan() of the last vertex reached.
  std::size_t reachedIndex(int robot) const { return at(robot).reached; }
  /// The vertex after the last one reached, or -1 at the end of the plan.
  VertexId nextVertex(int robot) const;
  /// The robot has reached nextVertex(): appends it to the flown path. Returns false (no change) at the end of
  /// the plan or for a robot that is not alive.
  bool advance(int robot);
  /// The robot was seen at (x, y) [m, map frame of GridMap]. Its flight since it was last seen is taken as the
  /// straight segment from there (the first pose: the point itself); every next vertex of its plan whose cell
  /// centre that segment passes within `tolerance` [m] is reached (advance()), in plan order, each matched on
  /// the part of the segment after the previous match. So poses that are sparse or dropped (at many times real
  /// time, or when the node falls behind) do not hide the vertices flown past between them. Returns true when
  /// the robot advanced.
  bool observePosition(int robot, double x, double y, double tolerance);
  const Path& flown(int robot) const { return at(robot).flown; }
  std::vector<Path> flownPaths() const;
  /// Free vertices on no flown path, increasing ids.
  std::vector<VertexId> missingVertices() const;

  /// The robot says it has flown plan `plan_id`. Returns true when that is its current plan (stale or repeated
  /// reports, and reports of robots that are not alive, return false and change nothing).
  bool reportCompleted(int robot, std::uint32_t plan_id);
  /// Marks a robot that has reported completion done even though not every vertex of its plan was seen reached
  /// (the missing ones are replanned by update()). Returns false if it had not reported or is not alive.
  bool acceptCompletion(int robot);

  /// Declares `robot` failed at `time_s` for `reason`; replans if vertices are missing and robots are alive.
  /// Returns the robots that got a new plan (empty when no replan was needed or nobody is left).
  /// Failing a robot that is not alive does nothing.
  std::vector<int> fail(int robot, double time_s, const std::string& reason);

  /// The run's status; when every alive robot is done but vertices are missing, replans them (their robots are
  /// stored in `replanned`, if given) and stays kRunning, unless max_replans is reached (kReplanLimit).
  Status update(std::vector<int>* replanned = nullptr);

  const std::vector<Failure>& failures() const { return failures_; }
  int replans() const { return replans_; }
  /// The plan_id of the latest plan.
  std::uint32_t latestPlanId() const { return plan_counter_; }
  /// Free vertices left out of the last replan because no alive robot can reach them.
  int outOfReach() const { return out_of_reach_; }

 private:
  struct Robot {
    bool alive = true;
    bool done = false;
    bool reported = false;
    std::uint32_t plan_id = 1;
    Path plan;
    std::size_t reached = 0;
    Path flown;
    bool seen = false;  ///< last_x, last_y hold where it was last seen [m]
    double last_x = 0.0;
    double last_y = 0.0;
  };

  const Robot& at(int robot) const;
  Robot& at(int robot);
  /// Replans the missing vertices among the alive robots; returns them.
  std::vector<int> replan();

  const NavigationGraph& graph_;
  std::vector<VertexId> starts_;
  std::vector<Robot> robots_;
  int max_replans_;
  int replans_ = 0;
  int out_of_reach_ = 0;
  std::uint32_t plan_counter_ = 1;
  std::vector<Failure> failures_;
  std::unique_ptr<ShortestPathSource> paths_;  ///< built at the first replan
};

}  // namespace swarm_coverage
