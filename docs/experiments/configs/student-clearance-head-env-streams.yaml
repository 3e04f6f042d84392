# student-clearance-head-env.yaml (the student shipped before: the LSTM student of
# teacher-clearance-head-env.pt, no obstacle velocities, the candidate head) trained for the
# 15-minute goal: episodes end to end in 16 rows (dagger.packing: streams; the padded batches of
# 32 computed about twice the real steps), at most 100 000 steps trained on per iteration
# (dagger.max_train_steps; the aggregate grows to 380 000), 7 iterations in place of 8.
# Made by docs/experiments/scripts/run.sh.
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
  scenarios_per_level: 40           # training seeds 0..39 of each level and environment (as the teacher)
  action_delay_steps: 1
  start: {position_min: [-1, -2, 1], position_max: [0.5, 2, 3], motors: hover}
  action: {mode: candidates}        # the teacher's: builtin:reactive's 135 wanted velocities
  curriculum:                       # the teacher's: the open field and the four environments
    - levels:
        - {level: easy, weight: 0.15}
        - {level: medium, weight: 0.25}
        - {level: easy, environment: warehouse, weight: 0.075}
        - {level: medium, environment: warehouse, weight: 0.075}
        - {level: easy, environment: street, weight: 0.075}
        - {level: medium, environment: street, weight: 0.075}
        - {level: easy, environment: forest, weight: 0.075}
        - {level: medium, environment: forest, weight: 0.075}
        - {level: easy, environment: wasteland, weight: 0.075}
        - {level: medium, environment: wasteland, weight: 0.075}
dagger:
  iterations: 7
  episodes_per_iteration: 64
  beta0: 1.0
  beta_decay: 0.5
  epochs: 3
  chunk: 50
  batch: 16
  packing: streams                  # episodes end to end in each row: no padding
  max_train_steps: 100000           # per iteration: the newest episodes and older ones drawn
  learning_rate: 0.001
  hidden: [256, 256]
  lstm: 256
  candidate_head: [32, 32]
  torch_threads: 1
validation:                         # selects the archive written (the best validation)
  level: medium
  episodes: 32
  first_seed: 900000
