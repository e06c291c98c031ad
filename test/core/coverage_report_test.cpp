#include "swarm_coverage/core/coverage_report.h"

#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "common/test_folders.h"
#include "swarm_coverage/core/atomic_file.h"
#include "swarm_coverage/core/json_writer.h"

namespace swarm_coverage {
namespace {

TEST(JsonWriter, WritesNestedValuesWithEscapes) {
  JsonWriter w;
  w.beginObject();
  w.key("a\"b");
  w.beginArray();
  w.value(1);
  w.value(2.5);
  w.value(true);
  w.value("x\ny");
  w.null();
  w.endArray();
  w.key("r");
  w.value(0.0012);
  w.key("whole");
  w.value(3.0);
  w.endObject();
  EXPECT_EQ(w.str(), "{\"a\\\"b\":[1,2.5,true,\"x\\ny\",null],\"r\":0.0012,\"whole\":3.0}");
}

TEST(JsonWriter, RejectsMisuse) {
  JsonWriter w;
  w.beginObject();
  EXPECT_THROW(w.value(1), std::logic_error);
  EXPECT_THROW(w.str(), std::logic_error);
  EXPECT_THROW(w.endArray(), std::logic_error);
}

TEST(CoverageReport, MetricsAndVerdictComeFromThePaths) {
  const NavigationGraph graph{GridMap(2, 2)};
  std::vector<RobotResult> robots(2);
  robots[0] = {0, 0, {0, 1, 0}};
  robots[1] = {1, 0, {0, 2, 3, 2, 0}};
  CoverageReport r = makeCoverageReport(graph, "m.txt", "greedy-fw", robots, 1);
  r.lower_bound = 2;
  EXPECT_EQ(r.free_cells, 4);
  EXPECT_EQ(r.metrics.max_length, 4);
  EXPECT_EQ(r.metrics.total_length, 6);
  EXPECT_TRUE(r.complete);
  EXPECT_FALSE(makeCoverageReport(graph, "m.txt", "x", {robots[0]}, 1).complete);
  const std::string json = toJson(r);
  EXPECT_NE(json.find("\"map\":{\"file\":\"m.txt\",\"width\":2,\"height\":2,\"free_cells\":4}"), std::string::npos);
  EXPECT_NE(json.find("{\"id\":1,\"start\":0,\"path\":[0,2,3,2,0]}"), std::string::npos);
  EXPECT_NE(json.find("\"metrics\":{\"max_length\":4,\"total_length\":6,\"std_length\":1.0,\"lower_bound\":2"),
            std::string::npos);
  EXPECT_NE(json.find("\"coverage\":{\"min_visits\":1,\"complete\":true}"), std::string::npos);
  EXPECT_EQ(json.find("unreachable_cells"), std::string::npos);
  r.unreachable_cells = 3;
  r.extra.push_back({"sim", "{\"kind\":\"kinematic\"}"});
  EXPECT_NE(toJson(r).find("\"unreachable_cells\":3,\"sim\":{\"kind\":\"kinematic\"}}"), std::string::npos);
}

TEST(CoverageReport, LaunchRunSectionsComeInOneOrderBeforeTheExtras) {
  const NavigationGraph graph{GridMap(2, 1)};
  CoverageReport r = makeCoverageReport(graph, "m.txt", "nc", {{0, 0, {0, 1}}}, 1);
  r.runtime_s = 2.0;
  addExtraField(&r, "replans", 2);
  addExtraField(&r, "paths_from", "pose");
  addExtraField(&r, "not_arrived", std::vector<int>{0, 3});
  addExtraField(&r, "gap", std::numeric_limits<double>::quiet_NaN());
  r.ended_by = "coverage";
  r.has_failures = true;
  r.failures.push_back(FailureRecord{1, 2.5, "silent"});
  r.has_sim = true;
  r.sim = SimFigures{"bullet", 10.0, 0.5, 20.0, 0};
  r.has_images = true;
  r.images = {"/tmp/top_view.png"};
  const std::string json = toJson(r);
  EXPECT_NE(json.find("\"runtime_s\":2.0,\"sim\":{\"kind\":\"bullet\",\"sim_time_s\":10.0,\"wall_time_s\":0.5,"
                      "\"real_time_factor\":20.0,\"collisions\":0},\"images\":[\"/tmp/top_view.png\"],"
                      "\"ended_by\":\"coverage\",\"failures\":[{\"robot\":1,\"time_s\":2.5,\"reason\":\"silent\"}],"
                      "\"replans\":2,\"paths_from\":\"pose\",\"not_arrived\":[0,3],\"gap\":null}\n"),
            std::string::npos)
      << json;
  EXPECT_EQ(json.find("images_error"), std::string::npos);
  r.images_error = "no ~images_dir";
  EXPECT_NE(toJson(r).find("\"images\":[\"/tmp/top_view.png\"],\"images_error\":\"no ~images_dir\",\"ended_by\""),
            std::string::npos);
}

TEST(CoverageReport, PhysicalMeasuresAreWrittenOnlyWhenKnown) {
  const NavigationGraph graph{GridMap(2, 1)};
  CoverageReport r = makeCoverageReport(graph, "m.txt", "nc", {{0, 0, {0, 1}}, {1, 1, {1, 0}}}, 1);
  std::string json = toJson(r);
  EXPECT_EQ(json.find("distance_m"), std::string::npos);
  EXPECT_EQ(json.find("energy_j"), std::string::npos);
  EXPECT_EQ(json.find("completion_time_s"), std::string::npos);
  r.robots[0].distance_m = 1.25;
  r.robots[0].energy_j = 640.5;
  r.robots[1].distance_m = 0.0;
  r.completion_time_s = 12.5;
  json = toJson(r);
  EXPECT_NE(json.find("{\"id\":0,\"start\":0,\"path\":[0,1],\"distance_m\":1.25,\"energy_j\":640.5}"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("{\"id\":1,\"start\":1,\"path\":[1,0],\"distance_m\":0.0}"), std::string::npos) << json;
  EXPECT_NE(json.find("\"coverage\":{\"min_visits\":1,\"complete\":true,\"completion_time_s\":12.5}"),
            std::string::npos)
      << json;
}

TEST(CoverageReport, UnreachableCellsCountAmongTheMapsFreeCells) {
  // 1 x 3 map ". # ." with the start at 0: the report is made on the reachable part {0}, the map has 2 free cells.
  GridMap map(3, 1);
  map.setBlocked(0, 1, true);
  const NavigationGraph whole(map);
  const NavigationGraph reachable(blockUnreachable(whole, {0}));
  CoverageReport r = makeCoverageReport(reachable, "m.txt", "x", {{0, 0, {0}}}, 1);
  EXPECT_EQ(r.free_cells, 1);
  addUnreachableCells(&r, 1);
  EXPECT_EQ(r.free_cells, 2);
  EXPECT_EQ(r.unreachable_cells, 1);
  EXPECT_TRUE(r.complete);
  EXPECT_THROW(addUnreachableCells(&r, 1), std::invalid_argument);
  CoverageReport fresh = makeCoverageReport(reachable, "m.txt", "x", {{0, 0, {0}}}, 1);
  EXPECT_THROW(addUnreachableCells(&fresh, -1), std::invalid_argument);
}

TEST(AtomicFile, WritesAllOrNothing) {
  const std::string dir = testing_support::freshTestDir("atomic_file");
  const std::string good = dir + "/atomic_good.txt";
  writeFileAtomically(good, "hello\n");
  std::ifstream in(good);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "hello\n");

  const std::string first = dir + "/atomic_first.txt";
  std::remove(first.c_str());
  EXPECT_THROW(writeFilesAtomically({{first, "a"}, {dir + "/no/such/dir/second.txt", "b"}}), std::runtime_error);
  EXPECT_FALSE(std::ifstream(first).good());  // the first file was not renamed into place either
}

}  // namespace
}  // namespace swarm_coverage
