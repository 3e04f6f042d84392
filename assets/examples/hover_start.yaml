# Initial state for `dodgebench simulate`: hovering 1 m above the origin, motors at hover speed.
position: [0, 0, 1]           # m
orientation_wxyz: [1, 0, 0, 0]
velocity: [0, 0, 0]           # m/s, world frame
body_rates: [0, 0, 0]         # rad/s, body frame
motor_speeds: hover           # or four speeds in rad/s (front-right, back-left, back-right, front-left)
