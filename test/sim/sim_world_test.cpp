#include "swarm_coverage/sim/sim_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "swarm_coverage/core/bfs_distances.h"
#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/sim/waypoint_planner.h"

namespace swarm_coverage {
namespace {

double tiltOf(const VehicleState& s) {
  return std::acos(std::min(1.0, std::cos(s.roll_pitch_yaw.x()) * std::cos(s.roll_pitch_yaw.y())));
}

// An open field: one free cell, no buildings.
GridMap openField() { return GridMap(1, 1); }

TEST(SimWorld, BuildsOneBuildingPerBlockedCell) {
  GridMap map(3, 2);
  map.setBlocked(0, 1, true);
  map.setBlocked(1, 2, true);
  SimWorldParams params;
  params.building_height = 7.5;
  const SimWorld world(map, params);
  EXPECT_EQ(world.buildingCount(), 2);
  EXPECT_EQ(world.map(), map);
  EXPECT_DOUBLE_EQ(world.params().building_height, 7.5);
  EXPECT_EQ(world.vehicleCount(), 0);
}

TEST(SimWorld, RejectsBadParametersAndPlacements) {
  GridMap map(3, 1);
  map.setBlocked(0, 1, true);  // building at x in [1, 2]
  SimWorldParams params;
  params.physics_rate = 0.0;
  EXPECT_THROW(SimWorld(map, params), std::invalid_argument);
  params = SimWorldParams();
  params.building_height = -1.0;
  EXPECT_THROW(SimWorld(map, params), std::invalid_argument);
  SimWorld world(map);
  EXPECT_THROW(world.addVehicle(1.5, 0.5, 3.0), std::invalid_argument);   // inside the building
  EXPECT_NO_THROW(world.addVehicle(1.5, 0.5, 12.0));                      // above it
  EXPECT_THROW(world.addVehicle(1.6, 0.5, 12.0), std::invalid_argument);  // on top of vehicle 0
  EXPECT_THROW(world.addVehicle(NAN, 0.5, 12.0), std::invalid_argument);
  EXPECT_THROW(world.setTarget(1, Eigen::Vector3d::Zero()), std::out_of_range);
  EXPECT_THROW(world.vehicleState(-1), std::out_of_range);
  EXPECT_THROW(world.step(-0.1), std::invalid_argument);
}

TEST(SimWorld, TheVehicleFootprintIsRoundNotSquare) {
  // 2 x 2 map, building on the upper-right cell: its corner is at (1, 1). A Firefly's rotor tips reach 0.338 m.
  GridMap map(2, 2);
  map.setBlocked(0, 1, true);
  const double r = SimWorldParams().vehicle.collisionRadius();
  SimWorld world(map);
  const double d = 0.32;  // centre at (1 - d, 1 - d): 0.45 m from the corner, inside a square of half width r
  ASSERT_LT(d, r);
  ASSERT_GT(std::hypot(d, d), r);
  EXPECT_NO_THROW(world.addVehicle(1.0 - d, 1.0 - d, 3.0));
  world.step(2.0);
  EXPECT_TRUE(world.collisions().empty());  // hovering 0.45 m diagonally off a corner touches nothing
  SimWorld other(map);
  EXPECT_THROW(other.addVehicle(1.0 - d, 1.5, 3.0), std::invalid_argument);  // 0.32 m from the wall's face
}

TEST(SimWorld, StepAdvancesWholeFixedStepsAndCarriesTheRest) {
  SimWorld world(openField());
  EXPECT_DOUBLE_EQ(world.fixedStep(), 0.001);
  world.step(0.0105);
  EXPECT_NEAR(world.time(), 0.010, 1e-12);
  world.step(0.0005);
  EXPECT_NEAR(world.time(), 0.011, 1e-12);
}

TEST(SimWorld, HoverHoldsAltitudeWithin5cm) {
  SimWorld world(openField());
  world.addVehicle(0.5, 0.5, 3.0);
  double worst = 0.0;
  for (int k = 0; k < 10000; ++k) {  // 10 s
    world.stepOnce();
    const VehicleState s = world.vehicleState(0);
    worst = std::max(worst, (s.position - Eigen::Vector3d(0.5, 0.5, 3.0)).norm());
  }
  EXPECT_LT(worst, 0.05);
  const VehicleState s = world.vehicleState(0);
  EXPECT_FALSE(s.crashed);
  EXPECT_NEAR(s.thrust, pelicanParams().hoverThrust(), 0.05);
  EXPECT_EQ(world.crashedCount(), 0);
}

TEST(SimWorld, RotorEnergyOfAHoverIsHoverPowerTimesTime) {
  SimWorld world(openField());
  world.addVehicle(0.5, 0.5, 3.0);
  EXPECT_EQ(world.rotorEnergy(0), 0.0);
  world.step(10.0);
  // 79.48 W (Multirotor.InducedPowerIsMomentumTheoryPerRotor) for 10 s, within 2 % (the hover settles)
  EXPECT_NEAR(world.rotorEnergy(0), 794.8, 794.8 * 0.02);
  // flying to a point 4 m away and back costs more than hovering as long
  SimWorld flying(openField());
  flying.addVehicle(0.5, 0.5, 3.0);
  flying.setTarget(0, Eigen::Vector3d(4.5, 0.5, 3.0));
  flying.step(5.0);
  flying.setTarget(0, Eigen::Vector3d(0.5, 0.5, 3.0));
  flying.step(5.0);
  EXPECT_GT(flying.rotorEnergy(0), world.rotorEnergy(0));
  EXPECT_THROW(world.rotorEnergy(1), std::out_of_range);
}

TEST(SimWorld, HoversAt500HzToo) {
  SimWorldParams params;
  params.physics_rate = 500.0;
  SimWorld world(openField(), params);
  world.addVehicle(0.0, 0.0, 2.0);
  world.step(5.0);
  EXPECT_LT((world.vehicleState(0).position - Eigen::Vector3d(0.0, 0.0, 2.0)).norm(), 0.05);
}

// Eq. 6.3 with psi_d != 0 in the closed loop: the vehicle turns to the heading and still reaches the point.
TEST(SimWorld, TracksHeadingAndPositionTogether) {
  SimWorld world(openField());
  world.addVehicle(0.0, 0.0, 3.0);
  world.setTarget(0, Eigen::Vector3d(1.0, -0.5, 3.5), 1.2);
  world.step(6.0);
  const VehicleState s = world.vehicleState(0);
  EXPECT_LT((s.position - Eigen::Vector3d(1.0, -0.5, 3.5)).norm(), 0.02);
  EXPECT_NEAR(s.roll_pitch_yaw.z(), 1.2, 0.01);
  EXPECT_LT(std::abs(s.roll_pitch_yaw.x()) + std::abs(s.roll_pitch_yaw.y()), 0.01);
}

// Measured with the default gains (config/controller_gains.yaml) at 1000 Hz: overshoot 1.2 cm (1.2 %), settled
// within 2 % (2 cm) after 2.04 s, within 5 cm after 1.79 s, peak tilt 21 degrees, altitude held within 1.6 cm. The
// assertions leave margins.
TEST(SimWorld, OneMetreStepSettlesWithSmallOvershoot) {
  SimWorld world(openField());
  world.addVehicle(0.0, 0.0, 3.0);
  world.setTarget(0, Eigen::Vector3d(1.0, 0.0, 3.0));
  double max_x = 0.0;
  double settled_at = 0.0;
  double max_z_error = 0.0;
  for (int k = 0; k < 8000; ++k) {  // 8 s
    world.stepOnce();
    const VehicleState s = world.vehicleState(0);
    max_x = std::max(max_x, s.position.x());
    max_z_error = std::max(max_z_error, std::abs(s.position.z() - 3.0));
    if (std::abs(s.position.x() - 1.0) > 0.02) settled_at = world.time();
  }
  const double overshoot = max_x - 1.0;
  EXPECT_GT(overshoot, 0.0);  // the integral term makes it slightly underdamped
  EXPECT_LT(overshoot, 0.03);
  EXPECT_GT(settled_at, 1.0);  // it cannot get there instantly
  EXPECT_LT(settled_at, 3.0);
  EXPECT_LT(max_z_error, 0.05);
  EXPECT_EQ(world.saturatedSteps(0), 0);
}

TEST(SimWorld, MixedPelicanAndFireflySwarmHoversAndSteps) {
  SimWorld world(openField());
  world.addVehicle(0.0, 0.0, 3.0);
  world.addVehicle(0.0, 3.0, 3.0, 0.0, fireflyParams());
  MultirotorParams moon = pelicanParams();
  moon.gravity = 1.62;
  EXPECT_THROW(world.addVehicle(0.0, 6.0, 3.0, 0.0, moon), std::invalid_argument);
  world.setTarget(0, Eigen::Vector3d(1.0, 0.0, 3.0));
  world.setTarget(1, Eigen::Vector3d(1.0, 3.0, 3.0));
  world.step(6.0);
  for (int i = 0; i < 2; ++i) {
    const VehicleState s = world.vehicleState(i);
    EXPECT_LT((s.position - Eigen::Vector3d(1.0, 3.0 * i, 3.0)).norm(), 0.02) << i;
    EXPECT_FALSE(s.crashed);
  }
  EXPECT_NEAR(world.vehicleState(1).thrust, fireflyParams().hoverThrust(), 0.05);
}

struct FlightStats {
  long saturated_steps = 0;
  double max_tilt = 0.0;
  double overshoot = 0.0;  // beyond the target along x [m]
  double final_error = 0.0;
  bool crashed = false;
};

// Flies 20 m along x, either straight at the target or through the §2.1 sub-targets.
FlightStats flyFar(bool with_sub_targets) {
  const GridMap map = openField();
  SimWorld world(map);
  world.addVehicle(0.0, 0.0, 4.0);
  WaypointPlannerParams params;
  params.mode = with_sub_targets ? ControlMode::kSim : ControlMode::kField;
  WaypointPlanner planner(map, 4.0, params);
  const Eigen::Vector3d target(20.0, 0.0, 4.0);
  planner.setTarget(target, world.vehicleState(0).position);
  FlightStats stats;
  for (int k = 0; k < 25000; ++k) {  // 25 s
    if (k % 20 == 0) {               // the planner runs at 50 Hz
      planner.update(world.vehicleState(0).position);
      world.setTarget(0, planner.command());
    }
    world.stepOnce();
    const VehicleState s = world.vehicleState(0);
    stats.max_tilt = std::max(stats.max_tilt, tiltOf(s));
    stats.overshoot = std::max(stats.overshoot, s.position.x() - 20.0);
  }
  stats.saturated_steps = world.saturatedSteps(0);
  stats.final_error = (world.vehicleState(0).position - target).norm();
  stats.crashed = world.vehicleState(0).crashed;
  return stats;
}

// Thesis §2.1: a far manipulating sphere makes the controller demand too much. Here the demand hits the tilt and
// acceleration limits (measured: 2.8 s of the 25 s saturated, tilt pinned at the 35 degree limit); through the
// sub-targets it never does (measured peak tilt 29 degrees).
TEST(SimWorld, FarTargetSaturatesWithoutSubTargetsAndNotWithThem) {
  const double tilt_limit = PositionControllerGains().max_tilt;
  const FlightStats direct = flyFar(false);
  EXPECT_GT(direct.saturated_steps, 1000);
  EXPECT_GT(direct.max_tilt, tilt_limit - 0.01);
  const FlightStats planned = flyFar(true);
  EXPECT_EQ(planned.saturated_steps, 0);
  EXPECT_LT(planned.max_tilt, tilt_limit - 0.05);
  EXPECT_LT(planned.overshoot, direct.overshoot);
  EXPECT_LT(planned.final_error, 0.2);
  EXPECT_FALSE(direct.crashed);
  EXPECT_FALSE(planned.crashed);
}

TEST(SimWorld, FlyingIntoABuildingCrashesAndDisablesTheVehicle) {
  GridMap map(3, 1);
  map.setBlocked(0, 1, true);  // building on x in [1, 2], 10 m tall
  SimWorld world(map);
  world.addVehicle(0.5, 0.5, 3.0);
  world.setTarget(0, Eigen::Vector3d(2.5, 0.5, 3.0));
  world.step(3.0);
  ASSERT_EQ(world.collisions().size(), 1u);
  const CollisionEvent& event = world.collisions()[0];
  EXPECT_EQ(event.vehicle, 0);
  EXPECT_EQ(event.kind, ContactKind::kBuilding);
  EXPECT_EQ(event.other_vehicle, -1);
  EXPECT_GT(event.time, 0.1);
  EXPECT_LT(event.position.x(), 1.0);  // stopped at the wall's face (x = 1 - half width)
  EXPECT_EQ(world.crashedCount(), 1);
  world.step(3.0);
  const VehicleState s = world.vehicleState(0);
  EXPECT_TRUE(s.crashed);
  EXPECT_LT(s.thrust, 0.01);                 // motors off
  EXPECT_LT(s.position.z(), 0.5);            // fell to the ground
  EXPECT_EQ(world.collisions().size(), 1u);  // a vehicle crashes once
}

TEST(SimWorld, FlyingOverABuildingIsFine) {
  GridMap map(3, 1);
  map.setBlocked(0, 1, true);
  SimWorldParams params;
  params.building_height = 2.0;
  SimWorld world(map, params);
  world.addVehicle(0.5, 0.5, 3.0);
  world.setTarget(0, Eigen::Vector3d(2.5, 0.5, 3.0));
  world.step(5.0);
  EXPECT_TRUE(world.collisions().empty());
  EXPECT_NEAR(world.vehicleState(0).position.x(), 2.5, 0.05);
}

TEST(SimWorld, TwoVehiclesFlownIntoEachOtherBothCrash) {
  SimWorld world(openField());
  world.addVehicle(-1.5, 0.0, 3.0);
  world.addVehicle(1.5, 0.0, 3.0);
  world.setTarget(0, Eigen::Vector3d(1.5, 0.0, 3.0));
  world.setTarget(1, Eigen::Vector3d(-1.5, 0.0, 3.0));
  world.step(3.0);
  ASSERT_EQ(world.collisions().size(), 2u);
  EXPECT_EQ(world.crashedCount(), 2);
  for (const CollisionEvent& event : world.collisions()) {
    EXPECT_EQ(event.kind, ContactKind::kVehicle);
    EXPECT_EQ(event.other_vehicle, 1 - event.vehicle);
    EXPECT_NEAR(event.position.x(), event.vehicle == 0 ? -0.34 : 0.34, 0.1);  // touching half widths
  }
  EXPECT_TRUE(world.vehicleState(0).crashed);
  EXPECT_TRUE(world.vehicleState(1).crashed);
}

TEST(SimWorld, VehiclesPassingAtDifferentHeightsDoNotCollide) {
  SimWorld world(openField());
  world.addVehicle(-1.5, 0.0, 3.0);
  world.addVehicle(1.5, 0.0, 4.0);
  world.setTarget(0, Eigen::Vector3d(1.5, 0.0, 3.0));
  world.setTarget(1, Eigen::Vector3d(-1.5, 0.0, 4.0));
  world.step(4.0);
  EXPECT_TRUE(world.collisions().empty());
}

TEST(SimWorld, LandingIsNotACrashButADiveIs) {
  SimWorld world(openField());
  world.addVehicle(-2.0, 0.0, 0.0);  // on the ground, motors idle
  world.addVehicle(2.0, 0.0, 5.0);
  world.setTarget(1, Eigen::Vector3d(2.0, 0.0, -10.0));
  world.step(4.0);
  EXPECT_FALSE(world.vehicleState(0).crashed);
  EXPECT_NEAR(world.vehicleState(0).position.z(), pelicanParams().body_half_height, 0.03);
  ASSERT_EQ(world.collisions().size(), 1u);
  EXPECT_EQ(world.collisions()[0].vehicle, 1);
  EXPECT_EQ(world.collisions()[0].kind, ContactKind::kGround);
}

std::vector<Eigen::Vector3d> windyTrajectory(std::uint64_t seed) {
  SimWorldParams params;
  params.seed = seed;
  params.wind.enabled = true;
  params.wind.mean = Eigen::Vector3d(2.0, -1.0, 0.0);
  params.wind.gust_stddev = 1.5;
  GridMap map(4, 4);
  map.setBlocked(1, 2, true);
  SimWorld world(map, params);
  world.addVehicle(0.5, 0.5, 2.0);
  world.addVehicle(3.5, 3.5, 3.0);
  world.setTarget(0, Eigen::Vector3d(0.5, 3.5, 2.5));
  world.setTarget(1, Eigen::Vector3d(3.5, 0.5, 2.0));
  std::vector<Eigen::Vector3d> trajectory;
  for (int k = 0; k < 300; ++k) {  // 3 s at 10 ms
    world.step(0.01);
    trajectory.push_back(world.vehicleState(0).position);
    trajectory.push_back(world.vehicleState(1).position);
    trajectory.push_back(world.wind());
  }
  return trajectory;
}

TEST(SimWorld, SameSeedSameTrajectoryBitForBit) {
  const std::vector<Eigen::Vector3d> a = windyTrajectory(7);
  const std::vector<Eigen::Vector3d> b = windyTrajectory(7);
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], b[k]) << "sample " << k;
  const std::vector<Eigen::Vector3d> c = windyTrajectory(8);
  double difference = 0.0;
  for (size_t k = 0; k < a.size(); ++k) difference = std::max(difference, (a[k] - c[k]).norm());
  EXPECT_GT(difference, 0.01);  // the gusts matter: another seed flies differently
}

TEST(SimWorld, WindPushesAndTheIntegralHoldsThePosition) {
  SimWorldParams params;
  params.wind.enabled = true;
  params.wind.mean = Eigen::Vector3d(3.0, 0.0, 0.0);
  params.wind.gust_stddev = 0.0;
  params.wind.gust_stddev_z = 0.0;
  SimWorld world(openField(), params);
  world.addVehicle(0.0, 0.0, 3.0);
  world.step(20.0);
  const VehicleState s = world.vehicleState(0);
  EXPECT_TRUE(world.wind().isApprox(Eigen::Vector3d(3.0, 0.0, 0.0)));
  EXPECT_LT(s.roll_pitch_yaw.y(), -0.02);  // leaning into the wind (pitch back against +x)
  EXPECT_LT((s.position - Eigen::Vector3d(0.0, 0.0, 3.0)).norm(), 0.05);
}

// Three vehicles fly shortest street paths across the bundled 20x20 city (2 m cells, 0.66 m between the quad's
// 0.68 m frame and each wall), vertex by vertex through the §2.1 planner, at their own flight heights.
TEST(SimWorld, StreetFlightsThroughTheCityDoNotTouchBuildings) {
  GridMap map = loadMap(SWARM_COVERAGE_SOURCE_DIR "/maps/city_20x20.txt");
  map.setCellSize(2.0);
  const NavigationGraph graph(map);
  const VertexId starts[] = {map.idOf(0, 0), map.idOf(19, 19), map.idOf(0, 19)};
  const VertexId goals[] = {map.idOf(19, 19), map.idOf(0, 0), map.idOf(19, 0)};
  SimWorld world(map);
  std::vector<WaypointPlanner> planners;
  std::vector<std::vector<VertexId>> routes;
  for (int i = 0; i < 3; ++i) {
    planners.emplace_back(map, 2.0 + i);
    routes.push_back(bfsTree(graph, starts[i]).pathTo(goals[i]));
    ASSERT_GT(routes.back().size(), 20u);
    const Eigen::Vector3d p = planners[i].vertexPosition(starts[i]);
    world.addVehicle(p.x(), p.y(), p.z());
  }
  std::vector<size_t> next(3, 1);
  bool all_done = false;
  while (!all_done && world.time() < 300.0) {
    all_done = true;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d position = world.vehicleState(i).position;
      if (!planners[i].hasTarget() || planners[i].update(position)) {
        if (next[i] < routes[i].size()) planners[i].setTargetVertex(routes[i][next[i]++], position);
      }
      all_done = all_done && next[i] == routes[i].size() && planners[i].targetReached();
      world.setTarget(i, planners[i].command());
    }
    world.step(0.02);
  }
  EXPECT_TRUE(all_done) << "not all goals reached in " << world.time() << " s";
  EXPECT_TRUE(world.collisions().empty());
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT((world.vehicleState(i).position - planners[i].vertexPosition(goals[i])).norm(), 0.2) << i;
  }
}

}  // namespace
}  // namespace swarm_coverage
