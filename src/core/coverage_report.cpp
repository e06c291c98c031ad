#include "swarm_coverage/core/coverage_report.h"

#include <stdexcept>

#include "swarm_coverage/core/json_writer.h"

namespace swarm_coverage {

CoverageReport makeCoverageReport(const NavigationGraph& graph, const std::string& map_file,
                                  const std::string& algorithm, std::vector<RobotResult> robots, int min_visits) {
  CoverageReport r;
  r.map_file = map_file;
  r.width = graph.map().width();
  r.height = graph.map().height();
  r.free_cells = graph.vertexCount();
  r.algorithm = algorithm;
  r.robots = std::move(robots);
  std::vector<Path> paths;
  paths.reserve(r.robots.size());
  for (const RobotResult& robot : r.robots) paths.push_back(robot.path);
  r.metrics = computePathMetrics(paths);
  r.min_visits = min_visits;
  r.complete = isCoverageComplete(graph, countVisits(graph, paths), min_visits);
  return r;
}

void addUnreachableCells(CoverageReport* report, int unreachable) {
  if (unreachable < 0) throw std::invalid_argument("addUnreachableCells: negative count");
  if (report->unreachable_cells >= 0) throw std::invalid_argument("addUnreachableCells: already recorded");
  report->unreachable_cells = unreachable;
  report->free_cells += unreachable;
}

void addExtraField(CoverageReport* report, const std::string& key, const std::string& text) {
  report->extra.emplace_back(key, jsonQuote(text));
}

void addExtraField(CoverageReport* report, const std::string& key, const char* text) {
  addExtraField(report, key, std::string(text));
}

void addExtraField(CoverageReport* report, const std::string& key, int number) {
  addExtraField(report, key, static_cast<long long>(number));
}

void addExtraField(CoverageReport* report, const std::string& key, long long number) {
  JsonWriter w;
  w.value(number);
  report->extra.emplace_back(key, w.str());
}

void addExtraField(CoverageReport* report, const std::string& key, double number) {
  JsonWriter w;
  w.value(number);
  report->extra.emplace_back(key, w.str());
}

void addExtraField(CoverageReport* report, const std::string& key, const std::vector<int>& numbers) {
  JsonWriter w;
  w.beginArray();
  for (int n : numbers) w.value(n);
  w.endArray();
  report->extra.emplace_back(key, w.str());
}

void addExtraJson(CoverageReport* report, const std::string& key, const std::string& json) {
  report->extra.emplace_back(key, json);
}

namespace {

// One function per section of the result JSON (interfaces.md); each writes its key and value.

void writeMap(JsonWriter* w, const CoverageReport& report) {
  w->key("map");
  w->beginObject();
  w->key("file");
  w->value(report.map_file);
  w->key("width");
  w->value(report.width);
  w->key("height");
  w->value(report.height);
  w->key("free_cells");
  w->value(report.free_cells);
  w->endObject();
}

void writeRobots(JsonWriter* w, const std::vector<RobotResult>& robots) {
  w->key("robots");
  w->beginArray();
  for (const RobotResult& robot : robots) {
    w->beginObject();
    w->key("id");
    w->value(robot.id);
    w->key("start");
    w->value(robot.start);
    w->key("path");
    w->beginArray();
    for (VertexId v : robot.path) w->value(v);
    w->endArray();
    if (robot.distance_m >= 0.0) {
      w->key("distance_m");
      w->value(robot.distance_m);
    }
    if (robot.energy_j >= 0.0) {
      w->key("energy_j");
      w->value(robot.energy_j);
    }
    w->endObject();
  }
  w->endArray();
}

void writeMetrics(JsonWriter* w, const CoverageReport& report) {
  w->key("metrics");
  w->beginObject();
  w->key("max_length");
  w->value(report.metrics.max_length);
  w->key("total_length");
  w->value(report.metrics.total_length);
  w->key("std_length");
  w->value(report.metrics.std_length);
  w->key("lower_bound");
  w->value(report.lower_bound);
  if (!report.lower_bound_kind.empty()) {
    w->key("lower_bound_kind");
    w->value(report.lower_bound_kind);
  }
  w->endObject();
}

void writeCoverage(JsonWriter* w, const CoverageReport& report) {
  w->key("coverage");
  w->beginObject();
  w->key("min_visits");
  w->value(report.min_visits);
  w->key("complete");
  w->value(report.complete);
  if (report.completion_time_s >= 0.0) {
    w->key("completion_time_s");
    w->value(report.completion_time_s);
  }
  w->endObject();
}

void writeSim(JsonWriter* w, const SimFigures& sim) {
  w->key("sim");
  w->beginObject();
  w->key("kind");
  w->value(sim.kind);
  w->key("sim_time_s");
  w->value(sim.sim_time_s);
  w->key("wall_time_s");
  w->value(sim.wall_time_s);
  w->key("real_time_factor");
  w->value(sim.real_time_factor);
  w->key("collisions");
  w->value(sim.collisions);
  w->endObject();
}

void writeImages(JsonWriter* w, const std::vector<std::string>& paths) {
  w->key("images");
  w->beginArray();
  for (const std::string& path : paths) w->value(path);
  w->endArray();
}

void writeFailures(JsonWriter* w, const std::vector<FailureRecord>& failures) {
  w->key("failures");
  w->beginArray();
  for (const FailureRecord& failure : failures) {
    w->beginObject();
    w->key("robot");
    w->value(failure.robot);
    w->key("time_s");
    w->value(failure.time_s);
    w->key("reason");
    w->value(failure.reason);
    w->endObject();
  }
  w->endArray();
}

}  // namespace

std::string toJson(const CoverageReport& report) {
  JsonWriter w;
  w.beginObject();
  writeMap(&w, report);
  w.key("algorithm");
  w.value(report.algorithm);
  writeRobots(&w, report.robots);
  writeMetrics(&w, report);
  writeCoverage(&w, report);
  w.key("runtime_s");
  w.value(report.runtime_s);
  if (report.unreachable_cells >= 0) {
    w.key("unreachable_cells");
    w.value(report.unreachable_cells);
  }
  if (report.has_sim) writeSim(&w, report.sim);
  if (report.has_images) writeImages(&w, report.images);
  if (!report.images_error.empty()) {
    w.key("images_error");
    w.value(report.images_error);
  }
  if (!report.ended_by.empty()) {
    w.key("ended_by");
    w.value(report.ended_by);
  }
  if (report.has_failures) writeFailures(&w, report.failures);
  for (const auto& field : report.extra) {
    w.key(field.first);
    w.rawValue(field.second);
  }
  w.endObject();
  return w.str() + "\n";
}

}  // namespace swarm_coverage
