// FlightRecorder (trails and physical cell visits from positions) and replayPoseLog (scripts/replay's pose log).
#include "swarm_coverage/sim/flight_recorder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/test_folders.h"
#include "swarm_coverage/core/file_format_error.h"

namespace swarm_coverage {
namespace {

/// A 3 x 2 map of 1 m cells: row 0 (y in [1, 2)) holds cells 0 1 2, row 1 (y in [0, 1)) cells 3 4 5.
GridMap map3x2() { return GridMap(3, 2); }

std::string writeLog(const std::string& name, const std::string& text) {
  const std::string path = testing_support::testDir("flight_recorder_test") + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(FlightRecorder, CountsEachCellEntryAndTheFirstCellOnce) {
  FlightRecorder recorder(map3x2(), 0.25);
  // vehicle 0: cell 3 -> 4 -> 5 -> 4 along y = 0.5, sampled every 0.1 m
  for (int k = 0; k <= 20; ++k) recorder.record(0, Eigen::Vector3d(0.5 + 0.1 * k, 0.5, 1.0));
  for (int k = 0; k <= 10; ++k) recorder.record(0, Eigen::Vector3d(2.5 - 0.1 * k, 0.5, 1.0));
  EXPECT_EQ(recorder.visits(), (std::vector<int>{0, 0, 0, 1, 2, 1}));
  ASSERT_EQ(recorder.trails().size(), 1u);
  // points 0.25 m or more apart: 0.5, 0.8, 1.1, ... (a point every third sample of 0.1 m), then back
  EXPECT_NEAR(recorder.trails()[0][1].x(), 0.8, 1e-9);
  EXPECT_LT(recorder.trails()[0].size(), 15u);
  EXPECT_GT(recorder.trails()[0].size(), 8u);
}

TEST(FlightRecorder, OutsideTheMapCountsNothingAndReEntryCounts) {
  FlightRecorder recorder(map3x2());
  recorder.record(0, Eigen::Vector3d(0.5, 1.5, 1.0));   // cell 0
  recorder.record(0, Eigen::Vector3d(-0.5, 1.5, 1.0));  // outside
  recorder.record(0, Eigen::Vector3d(0.5, 1.5, 1.0));   // cell 0 again
  EXPECT_EQ(recorder.visits(), (std::vector<int>{2, 0, 0, 0, 0, 0}));
}

TEST(FlightRecorder, MarkersOnlyWhenEveryVehicleHasAPosition) {
  FlightRecorder recorder(map3x2());
  recorder.record(2, Eigen::Vector3d(2.5, 0.5, 1.0));
  EXPECT_EQ(recorder.vehicleCount(), 3);
  EXPECT_TRUE(recorder.sceneState().vehicles.empty());
  recorder.record(0, Eigen::Vector3d(0.5, 0.5, 1.0));
  recorder.record(1, Eigen::Vector3d(1.5, 0.5, 1.0));
  recorder.record(1, Eigen::Vector3d(1.52, 0.5, 1.0));  // closer than the spacing: not a trail point
  const SceneState state = recorder.sceneState();
  ASSERT_EQ(state.vehicles.size(), 3u);
  EXPECT_DOUBLE_EQ(state.vehicles[1].x(), 1.52);
  EXPECT_EQ(state.trails[1].size(), 1u);
  EXPECT_EQ(state.visit_counts, (std::vector<int>{0, 0, 0, 1, 1, 1}));
}

TEST(FlightRecorder, RejectsBadInput) {
  EXPECT_THROW(FlightRecorder(map3x2(), 0.0), std::invalid_argument);
  FlightRecorder recorder(map3x2());
  EXPECT_THROW(recorder.record(-1, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(recorder.record(0, Eigen::Vector3d(std::nan(""), 0.0, 0.0)), std::invalid_argument);
}

TEST(ReplayPoseLog, ReadsRobotAndPositionPerLine) {
  const std::string path = writeLog("ok.txt", "# robot x y z\n0 0.5 0.5 1\n\n1 2.5 1.5 1.5\n0 1.5 0.5 1\n");
  const FlightRecorder recorder = replayPoseLog(map3x2(), path);
  EXPECT_EQ(recorder.vehicleCount(), 2);
  EXPECT_EQ(recorder.visits(), (std::vector<int>{0, 0, 1, 1, 1, 0}));
  EXPECT_DOUBLE_EQ(recorder.trails()[1][0].z(), 1.5);
}

TEST(ReplayPoseLog, NamesTheFileAndLineOfABadLine) {
  const std::string path = writeLog("bad.txt", "0 0.5 0.5 1\n0 0.5 zero 1\n");
  try {
    replayPoseLog(map3x2(), path);
    FAIL() << "no error";
  } catch (const FileFormatError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 2);
  }
  EXPECT_THROW(replayPoseLog(map3x2(), writeLog("extra.txt", "0 1 1 1 7\n")), FileFormatError);
  EXPECT_THROW(replayPoseLog(map3x2(), writeLog("negative.txt", "-1 1 1 1\n")), FileFormatError);
  EXPECT_THROW(replayPoseLog(map3x2(), path + ".missing"), FileFormatError);
}

}  // namespace
}  // namespace swarm_coverage
