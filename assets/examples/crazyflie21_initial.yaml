# A starting point for identifying a Crazyflie 2.1 (stock brushed motors). NOT a fitted vehicle:
# mass (27 g without decks), arm length (46 mm) and inertia (Foerster 2015) are published
# figures; the thrust map, yaw torque coefficient, motor time constant, rate-controller gains and
# limits are rough guesses for `dodgebench fit` to replace. Units: SI.
format: dodgebench-vehicle/1
name: crazyflie21
description: Crazyflie 2.1 starting point for system identification (not fitted)
mass: 0.027
inertia: [16.57e-6, 16.66e-6, 29.26e-6]
rotors:                            # 46 mm arms in an X
  - {name: front_right, position: [0.0325, -0.0325], yaw_torque_sign: -1}
  - {name: back_left, position: [-0.0325, 0.0325], yaw_torque_sign: -1}
  - {name: back_right, position: [-0.0325, -0.0325], yaw_torque_sign: 1}
  - {name: front_left, position: [0.0325, 0.0325], yaw_torque_sign: 1}
yaw_torque_coefficient: 0.006      # m (guess)
thrust_map: [2.0e-8, 0, 0]         # N (guess)
motor_speed_range: [150, 2600]     # rad/s (idle speed a guess)
motor_time_constant: 0.03          # s (guess)
body_rate_limit: [10, 10, 5]       # rad/s (guess)
rate_controller_gain: [20, 20, 20] # 1/s (guess)
gravity: 9.81
collision_body:
  body_size: [0.06, 0.06, 0.03]
  propeller_radius: 0.0231
  propeller_thickness: 0.005
