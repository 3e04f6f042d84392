# teacher-lookahead-loop with 12 rounds of imitation in place of 8, and otherwise the same:
# its first 8 rounds are that run's (the same seed and labels), so this measures what 4 more
# rounds of DAgger on the actor's own states give. Made by docs/experiments/scripts/run.sh.
format: dodgebench-train/1
kind: teacher
environment:
  num_envs: 64
  threads: 2
  seed: 1
  observation:
    - {component: goal_velocity, value: [3, 0, 0]}
    - {component: rotation_matrix, order: column_major}
    - {component: position}
    - {component: velocity, frame: world}
    - {component: body_rates}
    - {component: world_box_distance, faces: [x_min, x_max, y_min, y_max, z_min, z_max]}
    - {component: candidate_clearance, count: 160, model: lookahead, clip: 3,
       speeds: [17, 14.45, 11.9, 8.5, 5.1]}   # builtin:lookahead's fan and model, the action's
  scenarios_per_level: 40           # training seeds 0..39 of each level
  action_delay_steps: 1             # as in the evaluation
  action: {mode: candidates, candidate_speeds: [17, 14.45, 11.9, 8.5, 5.1], velocity_gain: 4}
  start: {position_min: [-1, -2, 1], position_max: [0.5, 2, 3], motors: hover}
  curriculum:                       # one stage (the imitation used it too)
    - levels:
        - {level: easy, weight: 0.2}
        - {level: medium, weight: 0.4}
        - {level: hard, weight: 0.4}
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
  total_steps: 9600                 # one iteration (the critic's alone)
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
  candidate_head: [32, 32]        # the shared scorer's hidden widths
  init_log_std: -2.3                # std 0.1 of the action range
  warm_start:
    expert: "builtin:lookahead:speed=17"
    iterations: 12                  # teacher-lookahead-loop: 8
    episodes: 128
    epochs: 4                       # as the shipped teacher's
    minibatch: 512
    learning_rate: 0.001
    critic_iterations: 10
  torch_threads: 1                  # LibTorch intra-op threads (OpenMP spins against the envs)
  blas_threads: 2                   # OpenBLAS threads during the update (1 during rollouts)
validation:                         # 32 training-seed scenarios of medium and of hard
  suites:
    - {level: medium, episodes: 32}
    - {level: hard, episodes: 32}
  first_seed: 900000
  every: 1
