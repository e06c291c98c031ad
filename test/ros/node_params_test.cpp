// The node layer's parameter helpers (parsing, the starts and the coverage problem in parameter words), on
// hand-checkable inputs.
#include "swarm_coverage/ros/node_params.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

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

TEST(NodeParameters, CoverageProblemRefusalsNameTheParameters) {
  const std::string two_parts = SWARM_COVERAGE_SOURCE_DIR "/test/data/maps/thesis_two_components.txt";
  try {
    loadCoverageProblemParameters(two_parts, "", 2, false);
    FAIL() << "unreachable cells were accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find(two_parts), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("~allow_unreachable"), std::string::npos) << e.what();
  }
  const CoverageProblem allowed = loadCoverageProblemParameters(two_parts, "", 2, true);
  EXPECT_GT(allowed.unreachable_cells, 0);
  EXPECT_EQ(allowed.starts, (std::vector<VertexId>(2, allowed.starts[0])));
  EXPECT_THROW(loadCoverageProblemParameters(two_parts, "", 0, true), ParameterError);
  EXPECT_THROW(loadCoverageProblemParameters(two_parts, "1,2,3", 2, true), ParameterError);
  try {
    loadCoverageProblemParameters("/nonexistent/map.txt", "", 1, true);
    FAIL() << "a missing map was accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("~map"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swarm_coverage
