# The teacher configuration (12 M steps, curriculum easy -> easy + medium) with a third of
# the exploration noise (init_log_std -2.3): low-noise.yaml at full length.
# Made by: dodgebench train teacher --config low-noise-12M.yaml --out low-noise-12M.pt --curve low-noise-12M-curve.csv
format: dodgebench-train/1
kind: teacher
environment:
  num_envs: 64
  threads: 2
  seed: 1
  observation: teacher-v1
  scenarios_per_level: 200          # training seeds 0..199 of each level
  action_delay_steps: 1             # as in the evaluation
  start: {position_min: [-1, -2, 1], position_max: [0.5, 2, 3], motors: hover}
  curriculum:
    - until_steps: 6000000
      levels: [{level: easy}]
    - levels: [{level: easy, weight: 0.5}, {level: medium, weight: 0.5}]
  reward:
    progress: 0.1                   # per metre toward the goal (ours; the thesis rewards p_x)
    position: 0.0                   # thesis eq. 3 (k_position p_x)
    velocity: 0.02                  # thesis eq. 6-8
    velocity_mask: [0.95, 0.35, 0.35]
    velocity_cap: 10.0
    acceleration: 0.0               # thesis eq. 10
    jerk: 0.0                       # thesis eq. 12
    body_rate: -0.002               # thesis eq. 13
    proximity: -0.05                # thesis eq. 14, obstacles the drone closes in on
    proximity_count: 10
    proximity_margin: 0.1
    proximity_scale: 1.0
    proximity_ahead_only: true
    survive: 0.0                    # thesis eq. 15 (0.3 there; here the progress term drives)
    goal: 5.0
    crash: -10.0
    out_of_bounds: -10.0
ppo:                                # thesis Table 4.2 where it says, else ours
  total_steps: 12000000
  n_steps: 150
  epochs: 5
  minibatch: 2400
  learning_rate: 0.0007
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.3
  max_grad_norm: 0.5
  hidden: [256, 256]
  init_log_std: -2.3                # std 0.1 of the action range (the teacher: 0.3)
  torch_threads: 1                  # LibTorch intra-op threads (OpenMP spins against the envs)
  blas_threads: 2                   # OpenBLAS threads during the update (1 during rollouts)
validation:                         # selects the archive written (the best validation)
  level: easy
  episodes: 32
  first_seed: 900000
  every: 20
