// mapFrameJson (issue 12): the map frame the field bridge works in, by the project's own map loader.
#include "swarm_coverage/field/map_frame.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace swarm_coverage {
namespace {

const std::string kMap = std::string(SWARM_COVERAGE_SOURCE_DIR) + "/maps/omega2_6x6.txt";

TEST(MapFrameTest, BoundsAndStartCentres) {
  const std::string json = mapFrameJson(kMap, 2, "0,35");
  // 6 x 6 cells of 1 m: cell 0 (row 0, col 0) is centred at (0.5, 5.5), cell 35 (row 5, col 5) at (5.5, 0.5)
  EXPECT_NE(json.find("\"width\":6,\"height\":6,\"free_cells\":27,\"cell_size\":1.0"), std::string::npos) << json;
  EXPECT_NE(json.find("\"bounds\":{\"x_min\":0.0,\"x_max\":6.0,\"y_min\":0.0,\"y_max\":6.0}"), std::string::npos)
      << json;
  EXPECT_NE(json.find("\"starts\":[0,35]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"start_positions\":[[0.5,5.5],[5.5,0.5]]"), std::string::npos) << json;
}

TEST(MapFrameTest, DefaultStartIsTheFirstFreeCellForEveryRobot) {
  EXPECT_NE(mapFrameJson(kMap, 3, "").find("\"starts\":[0,0,0]"), std::string::npos);
  EXPECT_NE(mapFrameJson(kMap, 2, "7").find("\"starts\":[7,7]"), std::string::npos);
}

TEST(MapFrameTest, BadInputNamesWhatIsWrong) {
  auto message = [](const std::string& map, int robots, const std::string& starts) {
    try {
      mapFrameJson(map, robots, starts);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(kMap, 2, "3").rfind("starts: ", 0), 0u);      // cell 3 is blocked
  EXPECT_EQ(message(kMap, 2, "0,1,2").rfind("starts: ", 0), 0u);  // 3 starts for 2 robots
  EXPECT_EQ(message(kMap, 1, "x").rfind("starts: ", 0), 0u);
  EXPECT_EQ(message(kMap + ".missing", 1, "").rfind("map: ", 0), 0u);
  EXPECT_NE(message(kMap, 0, "").find("robots"), std::string::npos);
}

}  // namespace
}  // namespace swarm_coverage
