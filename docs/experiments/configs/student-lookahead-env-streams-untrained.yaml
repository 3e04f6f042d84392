# A measurement, not a recipe: student-lookahead-env's student before training. Its networks
# start as the teacher's and the LSTM's weight in the head is zero, so at a learning rate of
# 1e-12 (one epoch over 8 teacher-flown episodes) it flies as teacher-lookahead-env.pt would on
# the student's observation (estimated obstacle velocities). Scored on open-field hard and
# street-hard only. Made by docs/experiments/scripts/run.sh.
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
    - {component: candidate_clearance, count: 160, model: lookahead, clip: 3,
       speeds: [17, 14.45, 11.9, 8.5, 5.1, 2.5], obstacle_velocities: estimated}
  scenarios_per_level: 40           # training seeds 0..39 of each level (as the teacher)
  action_delay_steps: 1
  start: {position_min: [-1, -2, 1], position_max: [0.5, 2, 3], motors: hover}
  action: {mode: candidates, candidate_speeds: [17, 14.45, 11.9, 8.5, 5.1, 2.5], velocity_gain: 4}  # the teacher's
  curriculum:                       # the teacher's: the open field and the environments
    - levels:
        - {level: easy, weight: 0.1}
        - {level: medium, weight: 0.2}
        - {level: hard, weight: 0.3}
        - {level: easy, environment: warehouse, weight: 0.05}
        - {level: medium, environment: warehouse, weight: 0.05}
        - {level: easy, environment: street, weight: 0.05}
        - {level: medium, environment: street, weight: 0.05}
        - {level: easy, environment: forest, weight: 0.05}
        - {level: medium, environment: forest, weight: 0.05}
        - {level: easy, environment: wasteland, weight: 0.05}
        - {level: medium, environment: wasteland, weight: 0.05}
dagger:
  iterations: 1
  episodes_per_iteration: 8
  beta0: 1.0
  beta_decay: 0.5
  epochs: 1
  chunk: 50
  batch: 16
  packing: streams                  # episodes end to end in each row: no padding
  max_train_steps: 100000           # per iteration: the newest episodes and older ones drawn
  learning_rate: 1.0e-12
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
