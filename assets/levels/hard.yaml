# Level "hard": DodgeDrone's pre-release hard generator settings (uzh-rpg/agile_flight,
# obstacle_config.yaml at 8177c74; the organisers' pre-release hard scene was made with them),
# written in our level format: 988 static spheres, 88 at constant velocity up to 5 m/s, 44 with
# random accelerations of up to 30 m/s^2 redrawn every step. Placement as in medium.yaml.
format: dodgebench-level/1
name: hard
description: DodgeDrone's pre-release hard configuration (988 static, 88 constant-velocity, 44 random-acceleration spheres)
dt: 0.02
max_time: 30
placement: resample
start: dodgedrone_evaluation
pos_bb: [0, 60, -10, 10, 0, 10]
vel_bb: [-5, 5, -5, 5, -2, 2]
acc_bb: [-10, 10, -10, 10, -10, 10]
att_bb: [-180, 180, -90, 90, -180, 180]
omega_bb: [-180, 180, -90, 90, -180, 180]
angacc_bb: [-180, 180, -90, 90, -180, 180]
density: 1
scale: [0.1, 3]
exclusion_zone: [[-1, 1, -1, 1, 0, 2], [59, 61, -1, 1, 0, 5]]
groups:
  - {name: box_static_region1, traj_type: cc0000, density: 0.21, pos_bb: [0, 60, -10, 10, 0, 10]}
  - {name: box_static_region2, traj_type: cc0000, density: 0.41, pos_bb: [0, 60, -10, 10, 0, 10]}
  - {name: box_constvel_region2, traj_type: ccc000, density: 0.11, pos_bb: [20, 60, -10, 10, 0, 10], scale: [0.5, 2]}
  - {name: box_static_region3, traj_type: cc0000, density: 0.61, pos_bb: [40, 60, -10, 10, 0, 10]}
  - {name: box_randaccel_region3, traj_type: ccccr0, density: 0.11, pos_bb: [40, 60, -10, 10, 0, 10],
     vel_bb: [-1, 1, -1, 1, -1, 1], acc_bb: [-30, 30, -30, 30, -30, 30], scale: [0.5, 1.5]}
