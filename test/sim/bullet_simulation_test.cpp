// BulletSimulation, the ROS-free part of the bullet_sim node: spawning, flying to targets, trails, physical
// visit counts, crashes, and the end-of-run pictures.
#include "swarm_coverage/sim/bullet_simulation.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/test_folders.h"

namespace swarm_coverage {
namespace {

/// A 3 x 1 map of 1 m cells (cell centres (0.5, 0.5), (1.5, 0.5), (2.5, 0.5)), cell 1 blocked if asked.
GridMap row3(bool middle_blocked) {
  GridMap map(3, 1);
  if (middle_blocked) map.setBlocked(0, 1, true);
  return map;
}

SimWorldParams worldParams() {
  SimWorldParams p;
  p.physics_rate = 500.0;
  return p;
}

long fileSize(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return -1;
  return static_cast<long>(info.st_size);
}

TEST(SpawnPositions, StackVehiclesAboveTheirStartCells) {
  const GridMap map(3, 3);  // cell 0 is the top-left one: centre (0.5, 2.5); cell 4 the middle: (1.5, 1.5)
  const std::vector<Eigen::Vector3d> spawns = spawnPositions(map, {0, 4, 4}, 1.0, 0.5);
  ASSERT_EQ(spawns.size(), 3u);
  EXPECT_TRUE(spawns[0].isApprox(Eigen::Vector3d(0.5, 2.5, 1.0)));
  EXPECT_TRUE(spawns[1].isApprox(Eigen::Vector3d(1.5, 1.5, 1.5)));
  EXPECT_TRUE(spawns[2].isApprox(Eigen::Vector3d(1.5, 1.5, 2.0)));
  EXPECT_THROW(spawnPositions(map, {9}, 1.0, 0.5), std::out_of_range);
}

TEST(BulletSimulation, FliesToTargetsAndCountsCellEntries) {
  BulletSimulation sim(row3(false), worldParams(), {Eigen::Vector3d(0.5, 0.5, 1.0)});
  EXPECT_EQ(sim.visits(), (std::vector<int>{1, 0, 0}));  // the spawn cell counts once

  sim.setTarget(0, Eigen::Vector3d(1.5, 0.5, 1.0));
  EXPECT_TRUE(sim.advance(4.0).empty());
  EXPECT_NEAR(sim.state(0).position.x(), 1.5, 0.05);
  EXPECT_NEAR(sim.state(0).position.z(), 1.0, 0.05);
  EXPECT_EQ(sim.visits(), (std::vector<int>{1, 1, 0}));

  sim.setTarget(0, Eigen::Vector3d(0.5, 0.5, 1.0));
  for (int i = 0; i < 100; ++i) sim.advance(0.04);  // recorded every 40 ms, as the node does
  EXPECT_NEAR(sim.state(0).position.x(), 0.5, 0.05);
  EXPECT_EQ(sim.visits(), (std::vector<int>{2, 1, 0}));
  EXPECT_NEAR(sim.time(), 8.0, 1e-6);
  EXPECT_EQ(sim.collisions(), 0);

  const SceneState scene = sim.sceneState();
  ASSERT_EQ(scene.trails.size(), 1u);
  const std::vector<Eigen::Vector3d>& trail = scene.trails[0];
  EXPECT_TRUE(trail.front().isApprox(Eigen::Vector3d(0.5, 0.5, 1.0), 1e-3));
  // the spawn, one point at the end of the 4 s leg (x = 1.5), then the 1 m return recorded every 40 ms: a point
  // whenever the vehicle is 5 cm from the last one, at most one per call, so between 1 m / 10 cm and 100
  EXPECT_GE(trail.size(), 2u + 10u);
  EXPECT_LE(trail.size(), 2u + 100u);
  double farthest = 0.0;
  for (const Eigen::Vector3d& p : trail) farthest = std::max(farthest, p.x());
  EXPECT_NEAR(farthest, 1.5, 0.1);
  EXPECT_NEAR(trail.back().x(), 0.5, 0.1);
  ASSERT_EQ(scene.vehicles.size(), 1u);
  EXPECT_EQ(scene.visit_counts, sim.visits());
}

TEST(BulletSimulation, ACrashIsReportedOnceAndStopsTheRecord) {
  BulletSimulation sim(row3(true), worldParams(), {Eigen::Vector3d(0.5, 0.5, 1.0)});
  sim.setTarget(0, Eigen::Vector3d(2.5, 0.5, 1.0));  // straight through the building on cell 1
  std::vector<CollisionEvent> events;
  for (int i = 0; i < 100 && events.empty(); ++i) events = sim.advance(0.04);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].vehicle, 0);
  EXPECT_EQ(events[0].kind, ContactKind::kBuilding);
  EXPECT_LT(events[0].position.x(), 1.0);  // it hit the building's west wall (x = 1)
  EXPECT_EQ(sim.collisions(), 1);
  EXPECT_TRUE(sim.state(0).crashed);

  const std::size_t trail_points = sim.sceneState().trails[0].size();
  sim.setTarget(0, Eigen::Vector3d(0.5, 0.5, 3.0));  // ignored: its motors are off
  EXPECT_TRUE(sim.advance(2.0).empty());
  EXPECT_EQ(sim.collisions(), 1);
  EXPECT_EQ(sim.sceneState().trails[0].size(), trail_points);
  EXPECT_EQ(sim.visits()[2], 0);
}

TEST(BulletSimulation, StackedVehiclesShareAStartWithoutTouching) {
  const GridMap map = row3(false);
  BulletSimulation sim(map, worldParams(), spawnPositions(map, {0, 0, 0}, 1.0, 0.5));
  EXPECT_EQ(sim.vehicleCount(), 3);
  EXPECT_TRUE(sim.advance(3.0).empty());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(sim.state(i).position.z(), 1.0 + 0.5 * i, 0.05);
  EXPECT_EQ(sim.visits()[0], 3);
  // the same start at one height: the vehicles would overlap
  EXPECT_THROW(BulletSimulation(map, worldParams(), spawnPositions(map, {0, 0}, 1.0, 0.0)), std::invalid_argument);
  EXPECT_THROW(BulletSimulation(map, worldParams(), {Eigen::Vector3d(0.5, 0.5, 1.0)}, 0.0), std::invalid_argument);
}

TEST(BulletSimulation, WritesTheThreePictures) {
  BulletSimulation sim(row3(true), worldParams(), {Eigen::Vector3d(0.5, 0.5, 1.0), Eigen::Vector3d(2.5, 0.5, 1.5)});
  sim.setTarget(0, Eigen::Vector3d(0.5, 0.5, 2.0));
  sim.advance(2.0);
  const std::string folder = testing_support::testTmpPath("bullet_sim_pictures");
  const std::vector<std::string> written = sim.writeImages(folder);
  ASSERT_EQ(written, (std::vector<std::string>{folder + "/top_view.png", folder + "/perspective_view.png",
                                               folder + "/heat_map.png"}));
  for (const std::string& path : written) EXPECT_GT(fileSize(path), 1000) << path;
  EXPECT_EQ(sim.writeFrame(folder + "/frames", 0), folder + "/frames/frame_00000.png");
  EXPECT_GT(fileSize(folder + "/frames/frame_00000.png"), 1000);
  for (const std::string& path : written) std::remove(path.c_str());
}

}  // namespace
}  // namespace swarm_coverage
