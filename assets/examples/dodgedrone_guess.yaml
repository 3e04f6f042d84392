# The dodgedrone preset with c0, motor time constant, yaw torque coefficient and inertia moved
# 10-20 % off: the starting point of the log-fit example in docs/reference/fit.md.
format: dodgebench-vehicle/1
name: dodgedrone_guess
description: A deliberately wrong starting point (10-20 % off) for the log-fit example
mass: 0.752                        # kg
inertia: [0.0022, 0.0024, 0.0049]  # kg m^2, diagonal Jxx, Jyy, Jzz
rotors:                            # position (x, y) in the body frame, m
  - {name: front_right, position: [0.075, -0.10], yaw_torque_sign: -1}
  - {name: back_left, position: [-0.075, 0.10], yaw_torque_sign: -1}
  - {name: back_right, position: [-0.075, -0.10], yaw_torque_sign: 1}
  - {name: front_left, position: [0.075, 0.10], yaw_torque_sign: 1}
yaw_torque_coefficient: 0.026      # m: rotor yaw torque = coefficient * rotor thrust
thrust_map: [1.72e-6, 0, 0]          # N: thrust = c0 w^2 + c1 w + c2, w in rad/s
motor_speed_range: [150, 2800]     # rad/s (the table says "rpm"; the simulator used rad/s)
motor_time_constant: 0.028         # s, first-order motor lag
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
