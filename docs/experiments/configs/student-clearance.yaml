# NOTE: the run of this file recorded in docs/experiments/README.md (and its archive) used a
# dodgebench built before obstacle_velocities existed. That build ignored the key, so the LSTM
# saw the obstacle velocities: its archive's layout says privileged.
# A student of teacher-clearance.pt (the open-field teacher on the candidate_clearance
# observation). The student gets the same component without the obstacles' velocities
# (obstacle_velocities: false: every obstacle counts as standing still, so the layout is not
# privileged), and an MLP feeding a 256-unit LSTM infers how the obstacles move from the history.
# DAgger as assets/training/student.yaml, in the teacher's scenarios (the open field, easy /
# medium / hard). Made by docs/experiments/scripts/run.sh.
format: dodgebench-train/1
kind: student
environment:
  num_envs: 32
  threads: 2
  seed: 2
  observation:
    - {component: goal_velocity, value: [3, 0, 0]}
    - {component: rotation_matrix, order: column_major}
    - {component: position}
    - {component: velocity, frame: world}
    - {component: body_rates}
    - {component: world_box_distance, faces: [x_min, x_max, y_min, y_max, z_min, z_max]}
    - {component: candidate_clearance, count: 48, clip: 3, obstacle_velocities: false}
  scenarios_per_level: 40           # training seeds 0..39 of each level (as the teacher)
  action_delay_steps: 1
  start: {position_min: [-1, -2, 1], position_max: [0.5, 2, 3], motors: hover}
  action: {mode: candidates}        # the teacher's: builtin:reactive's 135 wanted velocities
  curriculum:                       # the teacher's
    - levels:
        - {level: easy, weight: 0.2}
        - {level: medium, weight: 0.4}
        - {level: hard, weight: 0.4}
dagger:
  iterations: 8
  episodes_per_iteration: 64
  beta0: 1.0
  beta_decay: 0.5
  epochs: 3
  chunk: 50
  batch: 32
  learning_rate: 0.001
  hidden: [256, 256]
  lstm: 256
  torch_threads: 1
validation:                         # selects the archive written (the best validation)
  level: medium
  episodes: 32
  first_seed: 900000
