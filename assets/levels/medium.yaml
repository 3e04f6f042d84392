# Level "medium": DodgeDrone's published default generator settings (uzh-rpg/agile_flight,
# envsim/generate_environment/obstacle_config.yaml at c0a8250), written in our level format.
# 468 static spheres and 132 moving ones (88 at constant velocity, 44 with random accelerations
# redrawn every step). Differences from DodgeDrone: placement tests the whole sphere over its
# whole trajectory (DodgeDrone tested the start centre and dropped failures) and redraws.
format: dodgebench-level/1
name: medium
description: DodgeDrone's default configuration (468 static, 88 constant-velocity, 44 random-acceleration spheres)
dt: 0.02            # s, trajectory step
max_time: 30        # s, trajectory length before the cut at the group box
placement: resample
start: dodgedrone_evaluation
# Defaults for every group (boxes: [min_x, max_x, min_y, max_y, min_z, max_z]; angles in deg).
pos_bb: [0, 60, -10, 10, 0, 10]
vel_bb: [-1, 1, -1, 1, -1, 1]
acc_bb: [-10, 10, -10, 10, -10, 10]
att_bb: [-180, 180, -90, 90, -180, 180]
omega_bb: [-180, 180, -90, 90, -180, 180]
angacc_bb: [-180, 180, -90, 90, -180, 180]
density: 1          # objects per m^2 of a group box's x-y area
scale: [0.1, 3]     # sphere diameter range, m
exclusion_zone: [[-3, 3, -3, 3, 0, 5], [57, 61, -3, 3, 0, 5]]
groups:
  - {name: box_static_region1, traj_type: cc0000, density: 0.11, pos_bb: [0, 60, -10, 10, 0, 10]}
  - {name: box_static_region2, traj_type: cc0000, density: 0.21, pos_bb: [0, 60, -10, 10, 0, 10]}
  - {name: box_constvel_region2, traj_type: ccc000, density: 0.11, pos_bb: [20, 60, -10, 10, 0, 10], scale: [0.5, 2]}
  - {name: box_static_region3, traj_type: cc0000, density: 0.21, pos_bb: [40, 60, -10, 10, 0, 10]}
  - {name: box_randaccel_region3, traj_type: ccccr0, density: 0.11, pos_bb: [40, 60, -10, 10, 0, 10],
     vel_bb: [-1, 1, -1, 1, -1, 1], acc_bb: [-5, 5, -5, 5, -5, 5], scale: [0.5, 1.5]}
