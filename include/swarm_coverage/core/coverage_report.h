/// @file coverage_report.h
/// The result JSON of every run (interfaces.md, "Result JSON"): `coverage plan` and `online`, and the reports of
/// the launch files (coverage_monitor, kernelNode). Each section (map, robots, metrics, coverage, sim, images,
/// ended_by, failures) is a typed member written by one function of coverage_report.cpp, so a field added to a
/// section appears in the report of every producer. Producer-specific fields go into `extra` (addExtraField).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/core/navigation_graph.h"

namespace swarm_coverage {

/// One robot's part of a result.
struct RobotResult {
  int id = 0;
  VertexId start = 0;
  Path path;  ///< start first; offline plans end at the start too
  double distance_m = -1.0;  ///< launch runs: metres flown, from the vehicle's poses (TrajectoryLength); < 0: unknown
  double energy_j = -1.0;    ///< Bullet runs: rotor energy [J] (SimWorld::rotorEnergy); < 0: unknown
};

/// "sim" of a launch run (interfaces.md): the figures of the simulator that flew the vehicles.
struct SimFigures {
  std::string kind;               ///< "kinematic", "bullet", ...
  double sim_time_s = 0.0;        ///< simulated time of the run [s]
  double wall_time_s = 0.0;       ///< wall time the simulator spent stepping it [s]
  double real_time_factor = 0.0;  ///< sim_time_s / wall_time_s (0 when no wall time passed)
  int collisions = 0;             ///< vehicles crashed
};

/// One "failures" entry of an offline launch run: a robot declared failed.
struct FailureRecord {
  int robot = 0;
  double time_s = 0.0;  ///< when, since the first START [s of ROS time]
  std::string reason;
};

/// Everything a result JSON holds. Metrics and coverage are derived from the paths by makeCoverageReport,
/// so the file is always true to its paths.
struct CoverageReport {
  std::string map_file;
  int width = 0;
  int height = 0;
  int free_cells = 0;  ///< free cells of the map file, unreachable ones included
  std::string algorithm;
  std::vector<RobotResult> robots;
  PathMetrics metrics;
  int lower_bound = 0;           ///< a proven lower bound on max_length (see lower_bound_kind)
  std::string lower_bound_kind;  ///< which bound, e.g. "closed-walk: max(even ceil((|V|-k)/N + 1), 2 max_v min_i d)"
  int min_visits = 1;
  bool complete = false;
  /// Launch runs: sim time from the run's start until every free cell had min_visits visits (online) or every
  /// robot had flown its plan (offline) [s]; written in "coverage" when >= 0.
  double completion_time_s = -1.0;
  double runtime_s = 0.0;
  int unreachable_cells = -1;  ///< written only when >= 0 (runs with --allow-unreachable); see addUnreachableCells
  bool has_sim = false;        ///< write "sim"
  SimFigures sim;
  bool has_images = false;          ///< write "images" (the pictures' paths; may be empty)
  std::vector<std::string> images;  ///< paths of the pictures written
  std::string images_error;         ///< written as "images_error" when not empty: why there are no pictures
  std::string ended_by;             ///< written as "ended_by" when not empty (coverage | timeout | ...)
  bool has_failures = false;        ///< write "failures"
  std::vector<FailureRecord> failures;
  /// Extra top-level fields as (key, already-serialised JSON value); written after the sections above, in order.
  std::vector<std::pair<std::string, std::string>> extra;
};

/// Fills map size, free cells, metrics and the coverage verdict (eq. 5.1 with `min_visits`) from the paths.
CoverageReport makeCoverageReport(const NavigationGraph& graph, const std::string& map_file,
                                  const std::string& algorithm, std::vector<RobotResult> robots, int min_visits);

/// For a run that covers only the part of the map its starts reach (--allow-unreachable): `report` was made on
/// that part (blockUnreachable), so its free_cells counts the reachable cells only. Records `unreachable` and
/// adds it back to free_cells, which thus always counts the map file's free cells ("map" of interfaces.md).
/// @throw std::invalid_argument for unreachable < 0 or a second call.
void addUnreachableCells(CoverageReport* report, int unreachable);

/// Adds a producer's own top-level field to `report`->extra: a JSON string, an integer, a number, an array of
/// integers, or (addExtraJson) an already-serialised JSON value, e.g. an object written with JsonWriter.
void addExtraField(CoverageReport* report, const std::string& key, const std::string& text);
void addExtraField(CoverageReport* report, const std::string& key, const char* text);
void addExtraField(CoverageReport* report, const std::string& key, int number);
void addExtraField(CoverageReport* report, const std::string& key, long long number);
void addExtraField(CoverageReport* report, const std::string& key, double number);
void addExtraField(CoverageReport* report, const std::string& key, const std::vector<int>& numbers);
void addExtraJson(CoverageReport* report, const std::string& key, const std::string& json);

/// Serialises a report as the result JSON of interfaces.md (one line, then a newline). Key order: map, algorithm,
/// robots, metrics, coverage, runtime_s, unreachable_cells, sim, images, images_error, ended_by, failures, then
/// `extra` in the order added.
std::string toJson(const CoverageReport& report);

}  // namespace swarm_coverage
