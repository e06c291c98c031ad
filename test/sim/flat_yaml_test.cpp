#include "swarm_coverage/sim/flat_yaml.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "swarm_coverage/sim/controller_gains.h"

namespace swarm_coverage {
namespace {

TEST(FlatYaml, ParsesKeysValuesAndComments) {
  const FlatYaml values = parseFlatYaml("# header\n---\na: 1.5   # trailing\n\n  b_2: -3e-2\nc:4\n");
  ASSERT_EQ(values.size(), 3u);
  EXPECT_DOUBLE_EQ(values.at("a"), 1.5);
  EXPECT_DOUBLE_EQ(values.at("b_2"), -0.03);
  EXPECT_DOUBLE_EQ(values.at("c"), 4.0);
}

TEST(FlatYaml, RejectsMalformedInput) {
  EXPECT_THROW(parseFlatYaml("a 1\n"), std::runtime_error);
  EXPECT_THROW(parseFlatYaml("a: one\n"), std::runtime_error);
  EXPECT_THROW(parseFlatYaml("a: 1 2\n"), std::runtime_error);
  EXPECT_THROW(parseFlatYaml("a:\n  b: 1\n"), std::runtime_error);  // nested YAML
  EXPECT_THROW(parseFlatYaml("a: 1\na: 2\n"), std::runtime_error);
  EXPECT_THROW(parseFlatYaml("a: nan\n"), std::runtime_error);
  EXPECT_THROW(readFlatYaml("/nonexistent/gains.yaml"), std::runtime_error);
}

TEST(FlatYaml, ErrorNamesSourceAndLine) {
  try {
    parseFlatYaml("a: 1\n\nb: x\n", "gains.yaml");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("gains.yaml:3:", 0), 0u) << e.what();
  }
}

TEST(ControllerGains, BundledFileMatchesTheDocumentedDefaults) {
  const ControllerGains gains = loadControllerGains(SWARM_COVERAGE_SOURCE_DIR "/config/controller_gains.yaml");
  const ControllerGains defaults;
  EXPECT_TRUE(gains.position.kp.isApprox(defaults.position.kp));
  EXPECT_TRUE(gains.position.ki.isApprox(defaults.position.ki));
  EXPECT_TRUE(gains.position.kd.isApprox(defaults.position.kd));
  EXPECT_TRUE(gains.position.integral_limit.isApprox(defaults.position.integral_limit));
  EXPECT_TRUE(gains.position.integral_zone.isApprox(defaults.position.integral_zone));
  EXPECT_DOUBLE_EQ(gains.position.max_accel_xy, defaults.position.max_accel_xy);
  EXPECT_DOUBLE_EQ(gains.position.max_accel_up, defaults.position.max_accel_up);
  EXPECT_DOUBLE_EQ(gains.position.max_accel_down, defaults.position.max_accel_down);
  EXPECT_NEAR(gains.position.max_tilt, 35.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(gains.position.max_tilt, defaults.position.max_tilt, 1e-3);
  EXPECT_DOUBLE_EQ(gains.position.min_thrust_ratio, defaults.position.min_thrust_ratio);
  EXPECT_DOUBLE_EQ(gains.position.max_thrust_ratio, defaults.position.max_thrust_ratio);
  EXPECT_TRUE(gains.attitude.kp.isApprox(defaults.attitude.kp));
  EXPECT_TRUE(gains.attitude.kd.isApprox(defaults.attitude.kd));
}

TEST(ControllerGains, MissingUnknownAndBadKeysAreErrors) {
  FlatYaml values = readFlatYaml(SWARM_COVERAGE_SOURCE_DIR "/config/controller_gains.yaml");
  EXPECT_NO_THROW(controllerGainsFrom(values));
  FlatYaml missing = values;
  missing.erase("position_kd_z");
  EXPECT_THROW(controllerGainsFrom(missing), std::runtime_error);
  FlatYaml unknown = values;
  unknown["position_kp_zz"] = 1.0;
  EXPECT_THROW(controllerGainsFrom(unknown), std::runtime_error);
  FlatYaml negative = values;
  negative["position_kp_xy"] = -1.0;
  EXPECT_THROW(controllerGainsFrom(negative), std::invalid_argument);
  FlatYaml thrust = values;
  thrust["max_thrust_ratio"] = 1.5;
  EXPECT_THROW(controllerGainsFrom(thrust), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
