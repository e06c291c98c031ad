# Gains and limits of the multirotor controllers (thesis §6.1), read by swarm_coverage::loadControllerGains().
# Flat `key: value` only. Every key is required; unknown keys are rejected.
# Tuned in the Bullet sim for the default AscTec Pelican-class vehicle (MultirotorParams, 1.5 kg).

# Outer loop, eq. 6.2: mu = -Kp e - Ki integral(e) - Kd (v - v_d), per axis; xy share a value.
position_kp_xy: 4.0               # [1/s^2]
position_kp_z: 6.0                # [1/s^2]
position_ki_xy: 0.4               # [1/s^3]
position_ki_z: 0.5                # [1/s^3]
position_kd_xy: 3.2               # [1/s]
position_kd_z: 4.5                # [1/s]
position_integral_limit_xy: 2.5   # bound on |integral of the error| [m s] (anti-windup; Ki x 2.5 = 1 m/s^2 of wind)
position_integral_limit_z: 1.0    # [m s]
position_integral_zone_xy: 0.3    # integrate only while |error| < this [m] (integral separation)
position_integral_zone_z: 0.3     # [m]

# Limits on mu and on the eq. 6.3 outputs.
max_accel_xy: 8.0                 # |(mu_x, mu_y)| [m/s^2]
max_accel_up: 5.0                 # mu_z upper bound [m/s^2]
max_accel_down: 5.0               # mu_z lower bound is -this [m/s^2]
max_tilt_deg: 35.0                # tilt of the thrust from vertical [deg]
min_thrust_ratio: 0.1             # of the vehicle's maximum total thrust
max_thrust_ratio: 0.9             # of the vehicle's maximum total thrust

# Inner loop: PD on the SO(3) attitude error, angular acceleration per rad and per rad/s.
attitude_kp_rp: 400.0             # roll and pitch [1/s^2]
attitude_kp_yaw: 60.0             # [1/s^2]
attitude_kd_rp: 32.0              # [1/s]
attitude_kd_yaw: 16.0             # [1/s]
