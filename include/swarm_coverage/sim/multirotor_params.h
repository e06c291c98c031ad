/// @file multirotor_params.h
/// Physical parameters of the simulated multirotor (thesis ch. 6: an AscTec Pelican-class quadcopter).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace swarm_coverage {

/// Rigid-body, rotor and aerodynamic parameters of a multirotor with `rotor_count` rotors evenly spaced on a
/// circle of radius `arm_length` in the body x-y plane (rotor i at angle first_rotor_angle + 2 pi i / n from the
/// body +x axis; 0 gives the Pelican's "+" layout), spinning in alternating directions. Body frame: x forward, y left,
/// z up (FLU); world frame: x east, y north, z up.
///
/// Sources of the defaults (pelicanParams()):
/// - mass 1.5 kg: chosen, plausible for a ~1.5 kg quad; it is a Pelican carrying its on-board computer and
///   sensors, below AscTec's published maximum take-off weight of 1.65 kg for the Pelican.
/// - arm length 0.21 m, rotor radius 0.128 m, motor time constants 0.0125 s (spin-up) / 0.025 s (spin-down),
///   moment constant 0.016 m, maximum rotor thrust 7.0 N (= motor constant 9.9865e-6 kg m x (838 rad/s)^2):
///   the published Pelican model of ETH's RotorS simulator (rotors_description/urdf/pelican.xacro).
/// - inertia diag(0.015, 0.015, 0.03) kg m^2: RotorS's Pelican inertia diag(0.01, 0.01, 0.02) for 1.0 kg,
///   scaled by the mass ratio 1.5 (chosen, plausible for a ~1.5 kg quad).
/// - linear drag 0.35 N s/m horizontal, 0.5 N s/m vertical, rotational drag 0.002 N m s: chosen, plausible for a
///   ~1.5 kg quad (terminal horizontal speed about 20 m/s at 30 degrees of tilt).
struct MultirotorParams {
  double mass = 1.5;                                              ///< [kg]
  Eigen::Vector3d inertia = Eigen::Vector3d(0.015, 0.015, 0.03);  ///< principal moments of inertia [kg m^2]
  int rotor_count = 4;                                            ///< rotors, >= 4 and even
  double first_rotor_angle = 0.0;           ///< angle of rotor 0 from body +x, counter-clockwise [rad]
  double arm_length = 0.21;                 ///< rotor hub distance from the centre [m]
  double rotor_radius = 0.128;              ///< propeller radius [m]
  double max_rotor_thrust = 7.0;            ///< per rotor [N]
  double moment_constant = 0.016;           ///< rotor drag torque / rotor thrust [m]
  double motor_time_constant_up = 0.0125;   ///< first-order lag while thrust rises [s]
  double motor_time_constant_down = 0.025;  ///< first-order lag while thrust falls [s]
  double linear_drag_xy = 0.35;             ///< horizontal drag force / airspeed [N s/m]
  double linear_drag_z = 0.5;               ///< vertical drag force / airspeed [N s/m]
  double angular_drag = 0.002;              ///< drag torque / body rate [N m s/rad]
  double body_half_height = 0.08;           ///< half height of the collision box [m]
  double gravity = 9.81;                    ///< [m/s^2]

  /// Sum of the rotors' maximum thrusts [N].
  double maxTotalThrust() const { return max_rotor_thrust * rotor_count; }
  /// Radius of the collision shape, a flat cylinder around the rotor tips: arm plus propeller [m]. (A square box of
  /// that half width would stick out 41% further at its corners than any propeller.)
  double collisionRadius() const { return arm_length + rotor_radius; }
  /// Hover thrust m g [N].
  double hoverThrust() const { return mass * gravity; }
};

/// The default vehicle: an AscTec Pelican-class quadcopter (sources in the MultirotorParams comment).
inline MultirotorParams pelicanParams() { return MultirotorParams(); }

/// An AscTec Firefly-class hexacopter, from the published Firefly model of ETH's RotorS simulator
/// (rotors_description/urdf/firefly.xacro): mass 1.5 kg, inertia diag(0.0347563, 0.0458929, 0.0977) kg m^2,
/// arm 0.215 m, rotors at 30 + 60 i degrees, propeller radius 0.1 m, motor time constants 0.025 s, moment
/// constant 0.016 m, maximum rotor thrust 6.0 N (= 8.54858e-6 kg m x (838 rad/s)^2). Drag as the Pelican's
/// (chosen, plausible).
inline MultirotorParams fireflyParams() {
  MultirotorParams p;
  p.mass = 1.5;
  p.inertia = Eigen::Vector3d(0.0347563, 0.0458929, 0.0977);
  p.rotor_count = 6;
  p.first_rotor_angle = M_PI / 6;
  p.arm_length = 0.215;
  p.rotor_radius = 0.1;
  p.max_rotor_thrust = 8.54858e-6 * 838.0 * 838.0;
  p.moment_constant = 0.016;
  p.motor_time_constant_up = 0.025;
  p.motor_time_constant_down = 0.025;
  return p;
}

/// Checks that every parameter is positive/finite where it must be and the vehicle can hover.
/// @throw std::invalid_argument naming the first bad parameter.
void validate(const MultirotorParams& params);

}  // namespace swarm_coverage
