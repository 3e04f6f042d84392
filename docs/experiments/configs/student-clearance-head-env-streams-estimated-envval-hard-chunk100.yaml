# student-clearance-head-env-streams-estimated-envval-hard.yaml (the shipped student) with
# back-propagation through time over chunks of 100 steps (2 s) instead of 50. Nothing else
# differs. Made by docs/experiments/scripts/run.sh.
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
    - {component: candidate_clearance, count: 48, clip: 3, obstacle_velocities: estimated}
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
        - {level: hard, weight: 0.15}
        - {level: hard, environment: street, weight: 0.075}
dagger:
  iterations: 8
  episodes_per_iteration: 64
  beta0: 1.0
  beta_decay: 0.5
  epochs: 3
  chunk: 100
  batch: 16
  packing: streams                  # episodes end to end in each row: no padding
  max_train_steps: 100000           # per iteration: the newest episodes and older ones drawn
  learning_rate: 0.001
  hidden: [256, 256]
  lstm: 256
  candidate_head: [32, 32]
  torch_threads: 1
validation:                         # selects the archive written (the most successes over all)
  first_seed: 900000
  suites:
    - {level: medium, episodes: 32}
    - {level: medium, environment: warehouse, episodes: 16}
    - {level: medium, environment: street, episodes: 16}
    - {level: medium, environment: wasteland, episodes: 16}
    - {level: easy, environment: forest, episodes: 16}
    - {level: hard, episodes: 16}
