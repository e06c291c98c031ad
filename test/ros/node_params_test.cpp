// The ROS-free helpers of the node layer (parameter parsing, the kinematic vehicle), on hand-checkable inputs.
#include "swarm_coverage/ros/node_params.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "swarm_coverage/ros/kinematic_vehicle_node.h"

namespace swarm_coverage {
namespace {

TEST(NodeParameters, VertexLists) {
  EXPECT_EQ(parseVertexList("starts", ""), std::vector<VertexId>{});
  EXPECT_EQ(parseVertexList("starts", "3"), std::vector<VertexId>{3});
  EXPECT_EQ(parseVertexList("starts", "0, 5,17"), (std::vector<VertexId>{0, 5, 17}));
  EXPECT_THROW(parseVertexList("starts", "1,,2"), ParameterError);
  EXPECT_THROW(parseVertexList("starts", "1,-2"), ParameterError);
  EXPECT_THROW(parseVertexList("starts", "1,2,"), ParameterError);
  EXPECT_THROW(parseVertexList("starts", "a"), ParameterError);
}

TEST(NodeParameters, StartsResolution) {
  GridMap map(3, 1);
  map.setBlocked(0, true);
  const NavigationGraph g(map);
  EXPECT_EQ(resolveStarts(g, "", 2), (std::vector<VertexId>{1, 1}));  // first free cell for all
  EXPECT_EQ(resolveStarts(g, "2", 3), (std::vector<VertexId>{2, 2, 2}));
  EXPECT_EQ(resolveStarts(g, "2,1", 2), (std::vector<VertexId>{2, 1}));
  EXPECT_THROW(resolveStarts(g, "1,2", 3), ParameterError);
  try {
    resolveStarts(g, "0", 1);
    FAIL() << "a start on an obstacle was accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("obstacle"), std::string::npos) << e.what();
  }
  EXPECT_THROW(resolveStarts(g, "3", 1), ParameterError);
}

TEST(NodeParameters, ControlModesAndPositionalArguments) {
  EXPECT_EQ(parseControlMode("sim"), ControlMode::kSim);
  EXPECT_EQ(parseControlMode("field"), ControlMode::kField);
  EXPECT_THROW(parseControlMode("bullet"), ParameterError);
  char arg0[] = "quadNodeCount", arg1[] = "0", arg2[] = "__name:=quad_0", arg3[] = "map.txt";
  char* argv[] = {arg0, arg1, arg2, arg3};
  EXPECT_EQ(positionalArguments(4, argv), (std::vector<std::string>{"0", "map.txt"}));
}

TEST(NodeParameters, MapErrorsNameTheFile) {
  try {
    loadMapParameter("/nonexistent/map.txt");
    FAIL() << "a missing map was accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/map.txt"), std::string::npos) << e.what();
  }
}

TEST(KinematicVehicle, FliesStraightAtItsSpeedAndStops) {
  KinematicVehicle v(Eigen::Vector3d(0, 0, 0), 2.0);
  v.setTarget(Eigen::Vector3d(3, 4, 0));  // 5 m away
  v.update(1.0);
  EXPECT_NEAR(v.position().x(), 1.2, 1e-12);
  EXPECT_NEAR(v.position().y(), 1.6, 1e-12);
  v.update(0.0);
  v.update(-1.0);
  EXPECT_NEAR(v.position().norm(), 2.0, 1e-12);
  v.update(10.0);  // would overshoot: stops on the target
  EXPECT_EQ(v.position(), Eigen::Vector3d(3, 4, 0));
  EXPECT_THROW(KinematicVehicle(Eigen::Vector3d::Zero(), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
