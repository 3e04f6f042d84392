# Short comparison run (3 M steps, easy level only, same seed): the baseline with one change, the
# velocity action (see velocity-action.yaml) and the thesis' two reward terms that our reward
# replaced: its position term k p_x (eq. 3) instead of our progress term, and its survival bonus
# 0.3 per step (eq. 15) instead of 0. The thesis gives no k_position; 0.0005 pays about what the
# progress term pays over a 60 m flight at 7 m/s (0.0005 x 60^2 / 2 / (7 x 0.02) = 6.4).
# Made by docs/experiments/scripts/run.sh.
format: dodgebench-train/1
kind: teacher
environment:
  num_envs: 64
  threads: 2
  seed: 1
  observation: teacher-v1
  scenarios_per_level: 200          # training seeds 0..199 of each level
  action_delay_steps: 1             # as in the evaluation
  action: {mode: velocity, velocity_centre: [7, 0, 0], velocity_scale: [7, 5, 3], velocity_gain: 3}
  start: {position_min: [-1, -2, 1], position_max: [0.5, 2, 3], motors: hover}
  curriculum:
    - until_steps: 100000000
      levels: [{level: easy}]
    - levels: [{level: easy, weight: 0.5}, {level: medium, weight: 0.5}]
  reward:
    progress: 0.0                   # ours (off here)
    position: 0.0005                # thesis eq. 3 (k_position p_x)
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
    survive: 0.3                    # thesis eq. 15
    goal: 5.0
    crash: -10.0
    out_of_bounds: -10.0
ppo:                                # thesis Table 4.2 where it says, else ours
  total_steps: 3000000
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
  init_log_std: -1.2                # std 0.3 of the action range (SB3: 1.0; too noisy to fly)
  torch_threads: 1                  # LibTorch intra-op threads (OpenMP spins against the envs)
  blas_threads: 2                   # OpenBLAS threads during the update (1 during rollouts)
validation:                         # selects the archive written (the best validation)
  level: easy
  episodes: 32
  first_seed: 900000
  every: 20
