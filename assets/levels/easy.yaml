# Level "easy": ours (DodgeDrone published no easy configuration). Half the static density of
# medium, slow constant-velocity spheres, and the two motion models DodgeDrone lacked: a few
# periodic crossers sweeping across the course and balls thrown across it.
format: dodgebench-level/1
name: easy
description: sparse static spheres, slow drifting spheres, periodic crossers and thrown balls
dt: 0.02
max_time: 30
placement: resample
start: dodgedrone_evaluation
pos_bb: [0, 60, -10, 10, 0, 10]
vel_bb: [-0.5, 0.5, -0.5, 0.5, -0.5, 0.5]
acc_bb: [0, 0, 0, 0, 0, 0]
att_bb: [-180, 180, -90, 90, -180, 180]
omega_bb: [0, 0, 0, 0, 0, 0]
angacc_bb: [0, 0, 0, 0, 0, 0]
density: 1
scale: [0.1, 2]
exclusion_zone: [[-3, 3, -3, 3, 0, 5], [57, 61, -3, 3, 0, 5]]
groups:
  - {name: static_all, traj_type: cc0000, density: 0.08, pos_bb: [0, 60, -10, 10, 0, 10]}
  - {name: static_far, traj_type: cc0000, density: 0.08, pos_bb: [30, 60, -10, 10, 0, 10]}
  - {name: drifting, traj_type: ccc000, density: 0.04, pos_bb: [10, 60, -10, 10, 0, 10], scale: [0.5, 1.5]}
  - {name: crossers, motion: periodic, count: 4, pos_bb: [15, 55, -2, 2, 1, 6], scale: [0.6, 1.2],
     amplitude: [3, 6], period: [8, 14]}
  - {name: thrown, motion: ballistic, count: 3, pos_bb: [20, 55, -10, 10, 0.5, 2], scale: [0.3, 0.6],
     vel_bb: [-0.5, 0.5, 2, 4, 3, 4.5], launch_time: [1, 8]}
