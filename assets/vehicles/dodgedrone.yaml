# The quadrotor of DodgeDrone's reinforcement-learning environment (Flightmare, the model in
# physics/MODEL.md) and of the thesis' dynamics table. This is the model the thesis'
# policies were trained in. Units: SI (kg, m, s, rad, N).
#
# The table (and Flightmare's config comment) says "max thrust = 8.50 N", but the simulator ran
# the motors up to 2800 rad/s, so each rotor reaches c0 * 2800^2 = 12.25 N. This preset follows
# the simulator; see `kingfisher` for DodgeDrone's 8.5 N evaluation vehicle.
format: dodgebench-vehicle/1
name: dodgedrone
description: DodgeDrone RL-environment quadrotor (Flightmare); the thesis' dynamics table
mass: 0.752                        # kg
inertia: [0.0025, 0.0021, 0.0043]  # kg m^2, diagonal Jxx, Jyy, Jzz
rotors:                            # position (x, y) in the body frame, m
  - {name: front_right, position: [0.075, -0.10], yaw_torque_sign: -1}
  - {name: back_left, position: [-0.075, 0.10], yaw_torque_sign: -1}
  - {name: back_right, position: [-0.075, -0.10], yaw_torque_sign: 1}
  - {name: front_left, position: [0.075, 0.10], yaw_torque_sign: 1}
yaw_torque_coefficient: 0.022      # m: rotor yaw torque = coefficient * rotor thrust
thrust_map: [1.562522e-6, 0, 0]    # N: thrust = c0 w^2 + c1 w + c2, w in rad/s
motor_speed_range: [150, 2800]     # rad/s (the table says "rpm"; the simulator used rad/s)
motor_time_constant: 0.033         # s, first-order motor lag
body_rate_limit: [6, 6, 2]         # rad/s, body-rate command clamp
rate_controller_gain: [20, 20, 40] # 1/s, body-rate P gain K in tau = J K (w_cmd - w) + w x J w
drag_linear: [0, 0, 0]             # N/(m/s), body frame
drag_cubic: [0, 0, 0]              # N/(m/s)^3, body frame
gravity: 9.8066                    # m/s^2 (Flightmare's value, not 9.81)
# Collision shape: a central box plus one disc per rotor. DodgeDrone's propellers have a radius of
# 0.0648 m; the box and the disc thickness are dodgebench's estimate of a 250 mm-class racing
# frame (the predecessor treated the drone as a point).
collision_body:
  body_size: [0.12, 0.08, 0.05]    # m, full extents of the central box (x, y, z)
  propeller_radius: 0.0648         # m
  propeller_thickness: 0.01        # m, disc height
  propeller_z: 0.0                 # m, disc centre height in the body frame
