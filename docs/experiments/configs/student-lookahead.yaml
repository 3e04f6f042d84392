# The fast teacher's student (teacher-lookahead.pt): the shipped student's recipe (DAgger, an MLP
# feeding a 256-unit LSTM, the candidate head with the skip, started from the teacher's networks)
# with the teacher's observation read with estimated obstacle velocities, its action and its
# open-field curriculum. Made by docs/experiments/scripts/run.sh.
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
    - {component: candidate_clearance, count: 160, behind: 1, model: lookahead, clip: 3,
       speeds: [16, 13.6, 11.2, 8, 4.8], obstacle_velocities: estimated}
  scenarios_per_level: 40           # training seeds 0..39 of each level (as the teacher)
  action_delay_steps: 1
  start: {position_min: [-1, -2, 1], position_max: [0.5, 2, 3], motors: hover}
  action: {mode: candidates, candidate_speeds: [16, 13.6, 11.2, 8, 4.8], velocity_gain: 4}  # the teacher's
  curriculum:                       # the teacher's: the open field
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
  batch: 16
  packing: streams                  # episodes end to end in each row: no padding
  max_train_steps: 100000           # per iteration: the newest episodes and older ones drawn
  learning_rate: 0.001
  hidden: [256, 256]
  lstm: 256
  candidate_head: [32, 32]
  skip: true                        # the head reads [MLP output, LSTM output]
  warm_start: teacher               # the MLP and the head start as the teacher's
  torch_threads: 1
validation:                         # the teacher's
  first_seed: 900000
  suites:
    - {level: medium, episodes: 32}
    - {level: hard, episodes: 32}
