// The kinematic stand-in of sim:=kinematic: straight flight at its speed, stopping on the target.
#include "swarm_coverage/sim/kinematic_vehicle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace swarm_coverage {
namespace {

TEST(KinematicVehicle, FliesStraightAtItsSpeedAndStops) {
  KinematicVehicle v(Eigen::Vector3d(0, 0, 0), 2.0);
  EXPECT_EQ(v.target(), Eigen::Vector3d(0, 0, 0));  // at rest where it starts
  v.setTarget(Eigen::Vector3d(3, 4, 0));            // 5 m away
  v.update(1.0);
  EXPECT_NEAR(v.position().x(), 1.2, 1e-12);
  EXPECT_NEAR(v.position().y(), 1.6, 1e-12);
  v.update(0.0);
  v.update(-1.0);
  EXPECT_NEAR(v.position().norm(), 2.0, 1e-12);
  v.update(10.0);  // would overshoot: stops on the target
  EXPECT_EQ(v.position(), Eigen::Vector3d(3, 4, 0));
}

TEST(KinematicVehicle, RefusesASpeedThatIsNotPositiveAndFinite) {
  EXPECT_THROW(KinematicVehicle(Eigen::Vector3d::Zero(), 0.0), std::invalid_argument);
  EXPECT_THROW(KinematicVehicle(Eigen::Vector3d::Zero(), -1.0), std::invalid_argument);
  EXPECT_THROW(KinematicVehicle(Eigen::Vector3d::Zero(), std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
