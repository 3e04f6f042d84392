# DodgeDrone's evaluation vehicle (the challenge's ROS simulation, "kingfisher"): mass 0.75 kg,
# each rotor capped at 8.5 N, body rates up to (10, 10, 4) rad/s. The rest of the model (inertia,
# arm geometry, motor lag, thrust map) is the same as `dodgedrone`. The 8.5 N cap is applied as a
# thrust limit (a motor speed of about 2332 rad/s); the speed range stays [150, 2800] rad/s.
# Units: SI (kg, m, s, rad, N).
format: dodgebench-vehicle/1
name: kingfisher
description: DodgeDrone evaluation quadrotor (agile_flight ROS simulation, 8.5 N per rotor)
mass: 0.75                         # kg
inertia: [0.0025, 0.0021, 0.0043]  # kg m^2, diagonal Jxx, Jyy, Jzz
rotors:                            # position (x, y) in the body frame, m
  - {name: front_right, position: [0.075, -0.10], yaw_torque_sign: -1}
  - {name: back_left, position: [-0.075, 0.10], yaw_torque_sign: -1}
  - {name: back_right, position: [-0.075, -0.10], yaw_torque_sign: 1}
  - {name: front_left, position: [0.075, 0.10], yaw_torque_sign: 1}
yaw_torque_coefficient: 0.022      # m: rotor yaw torque = coefficient * rotor thrust
thrust_map: [1.562522e-6, 0, 0]    # N: thrust = c0 w^2 + c1 w + c2, w in rad/s
motor_speed_range: [150, 2800]     # rad/s
motor_time_constant: 0.033         # s, first-order motor lag
rotor_thrust_max: 8.5              # N per rotor
body_rate_limit: [10, 10, 4]       # rad/s, body-rate command clamp
rate_controller_gain: [20, 20, 40] # 1/s, body-rate P gain
drag_linear: [0, 0, 0]             # N/(m/s), body frame
drag_cubic: [0, 0, 0]              # N/(m/s)^3, body frame
gravity: 9.8066                    # m/s^2
# Collision shape: a central box plus one disc per rotor. DodgeDrone's propellers have a radius of
# 0.0648 m; the box and the disc thickness are dodgebench's estimate of a 250 mm-class racing
# frame (the predecessor treated the drone as a point).
collision_body:
  body_size: [0.12, 0.08, 0.05]    # m, full extents of the central box (x, y, z)
  propeller_radius: 0.0648         # m
  propeller_thickness: 0.01        # m, disc height
  propeller_z: 0.0                 # m, disc centre height in the body frame
