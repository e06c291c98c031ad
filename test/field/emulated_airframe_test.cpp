// EmulatedAirframe and its pipe protocol (issue 12): the emulator's vehicle flies the project's multirotor model.
#include "swarm_coverage/field/emulated_airframe.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace swarm_coverage {
namespace {

std::vector<double> numbers(const std::string& reply) {
  std::istringstream in(reply);
  std::string verb;
  in >> verb;
  std::vector<double> out;
  double v = 0.0;
  while (in >> v) out.push_back(v);
  return out;
}

TEST(EmulatedAirframeTest, StartsOnTheGroundAtTheLocalOrigin) {
  EmulatedAirframe airframe;
  const VehicleState s = airframe.state();
  EXPECT_NEAR(s.position.x(), 0.0, 1e-9);
  EXPECT_NEAR(s.position.y(), 0.0, 1e-9);
  EXPECT_LT(s.position.z(), 0.2);
  EXPECT_FALSE(s.crashed);
}

TEST(EmulatedAirframeTest, ClimbsAndFliesToATarget) {
  EmulatedAirframe airframe(500.0);
  airframe.setTarget(Eigen::Vector3d(0.0, 0.0, 2.0), 0.0);
  for (int i = 0; i < 200; ++i) airframe.step(0.02);  // 4 s
  EXPECT_NEAR(airframe.state().position.z(), 2.0, 0.1);
  airframe.setTarget(Eigen::Vector3d(3.0, -1.0, 2.0), 0.0);
  for (int i = 0; i < 400; ++i) airframe.step(0.02);  // 8 s more
  const VehicleState s = airframe.state();
  EXPECT_NEAR(s.position.x(), 3.0, 0.1);
  EXPECT_NEAR(s.position.y(), -1.0, 0.1);
  EXPECT_NEAR(s.position.z(), 2.0, 0.1);
  EXPECT_LT(s.velocity.norm(), 0.2);
  EXPECT_NEAR(airframe.time(), 12.0, 1e-6);
  EXPECT_FALSE(s.crashed);
}

TEST(EmulatedAirframeTest, RejectsBadInput) {
  EXPECT_THROW(EmulatedAirframe(0.0), std::invalid_argument);
  EmulatedAirframe airframe;
  EXPECT_THROW(airframe.step(-0.1), std::invalid_argument);
  EXPECT_THROW(airframe.step(2.0), std::invalid_argument);
  EXPECT_THROW(airframe.setTarget(Eigen::Vector3d(0.0, std::nan(""), 1.0), 0.0), std::invalid_argument);
}

TEST(AirframeProtocolTest, AnswersAStepWithTheState) {
  EmulatedAirframe airframe;
  const std::vector<double> v = numbers(answerAirframeRequest(&airframe, "step 1.0 0 0 1.5 0"));
  ASSERT_EQ(v.size(), 11u);
  EXPECT_NEAR(v[0], 1.0, 1e-6);  // simulated time
  EXPECT_GT(v[3], 0.3);          // climbing
  EXPECT_GT(v[6], 0.0);          // upward speed
  EXPECT_EQ(v[10], 0.0);         // not crashed
  EXPECT_EQ(answerAirframeRequest(&airframe, "step 1.0 0 0 1.5 0").rfind("state ", 0), 0u);
}

TEST(AirframeProtocolTest, BadLinesAreErrorsAndLeaveTheAirframeAlone) {
  EmulatedAirframe airframe;
  for (const char* line : {"", "fly 1 2 3", "step", "step 0.1 0 0 1", "step 0.1 0 0 1 0 extra", "step x 0 0 1 0",
                           "step -1 0 0 1 0", "step 0.1 nan 0 1 0"}) {
    EXPECT_EQ(answerAirframeRequest(&airframe, line).rfind("error ", 0), 0u) << line;
  }
  EXPECT_EQ(airframe.time(), 0.0);
}

}  // namespace
}  // namespace swarm_coverage
