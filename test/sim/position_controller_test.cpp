#include "swarm_coverage/sim/position_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "swarm_coverage/sim/attitude_controller.h"

namespace swarm_coverage {
namespace {

const double kDt = 0.001;

// The thrust vector u R e3 the setpoint asks for.
Eigen::Vector3d thrustVector(const PositionController& c) {
  return c.getThrust() * rotationFromEuler(c.getAttitudeSetpoint()).col(2);
}

TEST(PositionController, AtTargetCommandsHover) {
  const MultirotorParams p = pelicanParams();
  PositionController c(p);
  c.setState(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d::Zero());
  c.setTarget(Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(c.update(kDt));
  EXPECT_NEAR(c.getThrust(), p.mass * p.gravity, 1e-12);
  EXPECT_TRUE(c.getAttitudeSetpoint().isZero(1e-12));
}

TEST(PositionController, Eq62IsPidOnPositionAndVelocity) {
  PositionControllerGains g;
  g.kp = Eigen::Vector3d(2, 3, 4);
  g.kd = Eigen::Vector3d(0.5, 1, 1.5);
  g.ki = Eigen::Vector3d(10, 10, 10);
  PositionController c(pelicanParams(), g);
  // e = x - x_d = (0.1, -0.2, 0.05), v - v_d = (0.2, 0, -0.1); one step integrates e * dt.
  c.setState(Eigen::Vector3d(0.1, -0.2, 1.05), Eigen::Vector3d(0.2, 0.1, -0.1));
  c.setTarget(Eigen::Vector3d(0, 0, 1), 0.0, Eigen::Vector3d(0, 0.1, 0));
  EXPECT_TRUE(c.update(0.01));
  const Eigen::Vector3d e(0.1, -0.2, 0.05);
  const Eigen::Vector3d expected =
      -g.kp.cwiseProduct(e) - g.ki.cwiseProduct(e * 0.01) - g.kd.cwiseProduct(Eigen::Vector3d(0.2, 0, -0.1));
  EXPECT_TRUE(c.getMu().isApprox(expected, 1e-12)) << c.getMu().transpose();
  EXPECT_TRUE(c.integral().isApprox(e * 0.01, 1e-12));
}

// Eq. 6.3 (as derived in the header): u R(phi_d, theta_d, psi_d) e3 must equal m (mu + g e3), for any yaw.
TEST(PositionController, Eq63ThrustVectorMatchesMuForAnyYaw) {
  const MultirotorParams p = pelicanParams();
  PositionController c(p);
  const double yaws[] = {0.0, 0.7, M_PI / 2, -2.5};
  for (double yaw : yaws) {
    c.setState(Eigen::Vector3d(-0.6, 0.4, 2.2), Eigen::Vector3d(0.1, -0.2, 0.0));
    c.setTarget(Eigen::Vector3d(0, 0, 2), yaw);
    ASSERT_TRUE(c.update(kDt));
    const Eigen::Vector3d wanted = p.mass * (c.getMu() + Eigen::Vector3d(0, 0, p.gravity));
    EXPECT_TRUE(thrustVector(c).isApprox(wanted, 1e-12)) << "yaw " << yaw;
    EXPECT_DOUBLE_EQ(c.getAttitudeSetpoint().z(), yaw);
  }
}

TEST(PositionController, TiltsTowardsTheTarget) {
  PositionController c(pelicanParams());
  c.setState(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  c.setTarget(Eigen::Vector3d(0.5, 0, 0));  // ahead in +x: pitch forward (theta > 0 tilts body z to +x)
  c.update(kDt);
  EXPECT_GT(c.getAttitudeSetpoint().y(), 0.1);
  EXPECT_NEAR(c.getAttitudeSetpoint().x(), 0.0, 1e-12);
  c.setTarget(Eigen::Vector3d(0, 0.5, 0));  // +y: roll negative
  c.update(kDt);
  EXPECT_LT(c.getAttitudeSetpoint().x(), -0.1);
  c.setTarget(Eigen::Vector3d(0.5, 0, 0), M_PI / 2);  // +x with the nose to +y: +x is body -y, roll positive
  c.update(kDt);
  EXPECT_GT(c.getAttitudeSetpoint().x(), 0.1);
  EXPECT_NEAR(c.getAttitudeSetpoint().y(), 0.0, 1e-12);
}

TEST(PositionController, FarTargetHitsTiltAndAccelerationLimits) {
  const MultirotorParams p = pelicanParams();
  PositionController c(p);
  c.setState(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  c.setTarget(Eigen::Vector3d(20, 0, 0));
  EXPECT_FALSE(c.update(kDt));
  EXPECT_TRUE(c.saturation().accel_xy);
  EXPECT_TRUE(c.saturation().tilt);
  const Eigen::Vector3d rpy = c.getAttitudeSetpoint();
  EXPECT_NEAR(std::acos(std::cos(rpy.x()) * std::cos(rpy.y())), c.gains().max_tilt, 1e-9);
}

TEST(PositionController, ThrustLimitsGiveUpHorizontalFirst) {
  const MultirotorParams p = pelicanParams();
  PositionControllerGains g;
  g.max_thrust_ratio = 0.6;  // 16.8 N: just above hover
  g.max_tilt = 1.2;
  PositionController c(p, g);
  c.setState(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  c.setTarget(Eigen::Vector3d(20, 0, 20));
  EXPECT_FALSE(c.update(kDt));
  EXPECT_TRUE(c.saturation().thrust);
  EXPECT_NEAR(c.getThrust(), 0.6 * p.maxTotalThrust(), 1e-9);
  EXPECT_NEAR(c.getMu().z(), 0.6 * p.maxTotalThrust() / p.mass - p.gravity, 1e-9);  // all thrust to climbing
  EXPECT_NEAR(c.getMu().x(), 0.0, 1e-9);
  c.setTarget(Eigen::Vector3d(0, 0, -20));  // diving: thrust floor
  EXPECT_FALSE(c.update(kDt));
  EXPECT_TRUE(c.saturation().accel_z);
  EXPECT_GE(c.getThrust(), 0.1 * p.maxTotalThrust() - 1e-12);
}

TEST(PositionController, IntegralIsBoundedAndDoesNotWindUpWhileSaturated) {
  PositionControllerGains g;
  g.integral_zone = Eigen::Vector3d(100, 100, 100);  // integrate everywhere for this test
  g.integral_limit = Eigen::Vector3d(0.5, 0.5, 0.5);
  PositionController c(pelicanParams(), g);
  c.setState(Eigen::Vector3d(-0.1, 0, 0), Eigen::Vector3d::Zero());
  c.setTarget(Eigen::Vector3d::Zero());
  for (int k = 0; k < 100000; ++k) c.update(kDt);  // 100 s of a small error: bounded by integral_limit
  EXPECT_NEAR(c.integral().x(), -0.5, 1e-12);

  PositionController s(pelicanParams(), g);
  s.setState(Eigen::Vector3d(-10, 0, 0), Eigen::Vector3d::Zero());  // saturated: output clipped
  s.setTarget(Eigen::Vector3d::Zero());
  for (int k = 0; k < 1000; ++k) s.update(kDt);
  EXPECT_TRUE(s.saturation().accel_xy);
  EXPECT_DOUBLE_EQ(s.integral().x(), 0.0);
}

TEST(PositionController, IntegralSeparationIgnoresLargeErrors) {
  PositionController c(pelicanParams());  // integral_zone 0.3 m
  c.setState(Eigen::Vector3d(0.2, 0, 0.5), Eigen::Vector3d::Zero());
  c.setTarget(Eigen::Vector3d::Zero());
  c.update(0.1);
  EXPECT_NEAR(c.integral().x(), 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(c.integral().z(), 0.0);
  c.resetIntegral();
  EXPECT_TRUE(c.integral().isZero());
}

TEST(PositionController, RejectsBadInput) {
  PositionController c(pelicanParams());
  EXPECT_THROW(c.update(0.0), std::invalid_argument);
  PositionControllerGains g;
  g.kp.x() = -1;
  EXPECT_THROW(c.setGains(g), std::invalid_argument);
  g = PositionControllerGains();
  g.max_tilt = 2.0;
  EXPECT_THROW(c.setGains(g), std::invalid_argument);
}

TEST(AttitudeController, EulerRoundTrip) {
  const Eigen::Vector3d rpy(0.3, -0.4, 2.0);
  EXPECT_TRUE(eulerFromRotation(rotationFromEuler(rpy)).isApprox(rpy, 1e-12));
}

TEST(AttitudeController, TorqueOpposesTheErrorAndTheRate) {
  const MultirotorParams p = pelicanParams();
  AttitudeController a(p);
  a.setState(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero());
  a.setSetpoint(Eigen::Vector3d::Zero());
  EXPECT_TRUE(a.update(kDt));
  EXPECT_TRUE(a.getTorque().isZero(1e-15));
  // Rolled by +0.1 rad, wanting level: small-angle error +0.1 about x, torque -J kp 0.1.
  a.setState(Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX())), Eigen::Vector3d::Zero());
  a.update(kDt);
  EXPECT_NEAR(a.getError().x(), std::sin(0.1), 1e-12);
  EXPECT_NEAR(a.getTorque().x(), -p.inertia.x() * a.gains().kp.x() * std::sin(0.1), 1e-12);
  EXPECT_NEAR(a.getTorque().y(), 0.0, 1e-12);
  // Yaw rate only: damping torque about z.
  a.setState(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 1.0));
  a.update(kDt);
  EXPECT_NEAR(a.getTorque().z(), -p.inertia.z() * a.gains().kd.z(), 1e-12);
  // Desired pitch +0.2 from level: positive pitch torque.
  a.setState(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero());
  a.setSetpoint(Eigen::Vector3d(0, 0.2, 0));
  a.update(kDt);
  EXPECT_GT(a.getTorque().y(), 0.0);
  EXPECT_THROW(a.update(-1.0), std::invalid_argument);
}

}  // namespace
}  // namespace swarm_coverage
