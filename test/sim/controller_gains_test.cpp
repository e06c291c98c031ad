#include "swarm_coverage/sim/controller_gains.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace swarm_coverage {
namespace {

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
