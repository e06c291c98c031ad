#include "swarm_coverage/sim/multirotor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace swarm_coverage {
namespace {

void settle(Multirotor& m, double seconds = 1.0) {
  for (int k = 0; k < static_cast<int>(seconds * 1000); ++k) m.update(0.001);
}

TEST(Multirotor, PelicanDefaultsAreConsistent) {
  const MultirotorParams p = pelicanParams();
  EXPECT_NO_THROW(validate(p));
  EXPECT_DOUBLE_EQ(p.maxTotalThrust(), 28.0);
  EXPECT_NEAR(p.hoverThrust(), 14.715, 1e-9);
  EXPECT_NEAR(p.collisionRadius(), 0.338, 1e-12);
}

TEST(Multirotor, InducedPowerIsMomentumTheoryPerRotor) {
  Multirotor m(pelicanParams());
  m.resetRotors(0.0);
  EXPECT_EQ(m.inducedPower(), 0.0);
  // Hover: each of the 4 rotors carries m g / 4 = 3.67875 N; P = T^1.5 / sqrt(2 rho pi r^2) per rotor with
  // rho = 1.225 kg/m^3, r = 0.128 m: 7.0560 / 0.35512 = 19.869 W per rotor, 79.48 W in all.
  m.resetRotors(pelicanParams().hoverThrust());
  EXPECT_NEAR(m.inducedPower(), 79.48, 0.01);
  // 1.5 times the thrust costs 1.5^1.5 times the power.
  m.resetRotors(1.5 * pelicanParams().hoverThrust());
  EXPECT_NEAR(m.inducedPower(), 79.48 * std::pow(1.5, 1.5), 0.03);
}

TEST(Multirotor, RejectsImpossibleVehicles) {
  MultirotorParams p;
  p.mass = 0.0;
  EXPECT_THROW(Multirotor{p}, std::invalid_argument);
  p = MultirotorParams();
  p.rotor_count = 3;
  EXPECT_THROW(Multirotor{p}, std::invalid_argument);
  p = MultirotorParams();
  p.max_rotor_thrust = 3.0;  // 12 N < m g
  EXPECT_THROW(Multirotor{p}, std::invalid_argument);
}

TEST(Multirotor, RotorLayoutIsPlusShaped) {
  const Multirotor m(pelicanParams());
  EXPECT_TRUE(m.rotorPosition(0).isApprox(Eigen::Vector3d(0.21, 0, 0)));
  EXPECT_NEAR(m.rotorPosition(1).x(), 0.0, 1e-12);
  EXPECT_NEAR(m.rotorPosition(1).y(), 0.21, 1e-12);
}

TEST(Multirotor, ProducesTheCommandedWrenchAfterTheLag) {
  Multirotor m(pelicanParams());
  const Eigen::Vector3d torque(0.3, -0.2, 0.05);
  m.setCommand(15.0, torque);
  settle(m);
  EXPECT_NEAR(m.thrust(), 15.0, 1e-9);
  EXPECT_TRUE(m.torque().isApprox(torque, 1e-9)) << m.torque().transpose();
  // Roll torque +0.3 N m = l (f_left - f_right): rotor 1 (+y) pushes harder than rotor 3 (-y).
  EXPECT_NEAR(m.rotorThrusts()[1] - m.rotorThrusts()[3], 0.3 / 0.21, 1e-9);
}

TEST(Multirotor, HexacopterAllocationProducesTheWrench) {
  const MultirotorParams p = fireflyParams();
  EXPECT_NO_THROW(validate(p));
  EXPECT_NEAR(p.maxTotalThrust(), 36.02, 0.01);
  Multirotor m(p);
  EXPECT_NEAR(m.rotorPosition(0).x(), 0.215 * std::cos(M_PI / 6), 1e-12);
  EXPECT_NEAR(m.rotorPosition(0).y(), 0.215 * 0.5, 1e-12);
  const Eigen::Vector3d torque(-0.4, 0.3, -0.1);
  m.setCommand(18.0, torque);
  EXPECT_TRUE(m.update(1.0));
  EXPECT_NEAR(m.thrust(), 18.0, 1e-6);
  EXPECT_TRUE(m.torque().isApprox(torque, 1e-6)) << m.torque().transpose();
}

TEST(Multirotor, FirstOrderMotorLag) {
  Multirotor m(pelicanParams());
  m.resetRotors(0.0);
  m.setCommand(20.0, Eigen::Vector3d::Zero());
  m.update(0.0125);  // one spin-up time constant (the lag is discretised exactly)
  EXPECT_NEAR(m.thrust(), 20.0 * (1.0 - std::exp(-1.0)), 0.01);
  settle(m);
  m.setCommand(10.0, Eigen::Vector3d::Zero());
  m.update(0.025);  // one spin-down time constant
  EXPECT_NEAR(m.thrust(), 10.0 + 10.0 * std::exp(-1.0), 0.01);
}

TEST(Multirotor, ClipsToRotorLimitsKeepingTorque) {
  Multirotor m(pelicanParams());
  m.setCommand(27.0, Eigen::Vector3d(0.5, 0.0, 0.0));  // rotor 1 would need 6.75 + 1.19 > 7 N
  EXPECT_FALSE(m.update(0.001));
  settle(m);
  EXPECT_LE(m.rotorThrusts().maxCoeff(), 7.0 + 1e-12);
  EXPECT_NEAR(m.torque().x(), 0.5, 1e-9);  // collective gave way, torque kept
  EXPECT_LT(m.thrust(), 27.0);
  m.setCommand(14.0, Eigen::Vector3d::Zero());
  EXPECT_TRUE(m.update(0.001));
}

TEST(Multirotor, MotorsOffSpinDown) {
  Multirotor m(pelicanParams());
  m.resetRotors(m.params().hoverThrust());
  m.setMotorsEnabled(false);
  m.setCommand(20.0, Eigen::Vector3d::Zero());
  settle(m);
  EXPECT_LT(m.thrust(), 1e-6);
  EXPECT_THROW(m.update(0.0), std::invalid_argument);
  EXPECT_THROW(m.resetRotors(100.0), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
