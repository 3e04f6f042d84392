# The student: observation student-v1 (no obstacle velocities), a slot encoder (each obstacle
# slot with the drone's velocity through one shared MLP, max-pooled over the slots) feeding an
# MLP and a 256-unit LSTM, whose head gives one logit per candidate of the teacher's candidates
# action. Trained from the teacher by DAgger: whole episodes are flown by the teacher
# (probability beta, halved each iteration) or by the student, the teacher labels every state
# visited with the candidate it flies toward, and the student learns on the aggregate by
# truncated back-propagation through time (cross-entropy) over consecutive 50-step chunks of
# each episode, its memory carried across chunks and reset at episode starts.
format: dodgebench-train/1
kind: student
environment:
  num_envs: 32
  threads: 2
  seed: 2
  observation: student-v1
  scenarios_per_level: 200          # training seeds 0..199 (as the teacher)
  action_delay_steps: 1
  start: {position_min: [-1, -2, 1], position_max: [0.5, 2, 3], motors: hover}
  action: {mode: candidates}        # the teacher's: builtin:reactive's 135 wanted velocities
  curriculum:
    - levels: [{level: easy, weight: 0.5}, {level: medium, weight: 0.5}]   # the teacher's
dagger:
  iterations: 14
  episodes_per_iteration: 64
  beta0: 1.0
  beta_decay: 0.5
  epochs: 3
  chunk: 50
  batch: 32
  learning_rate: 0.001
  hidden: [256, 256]
  slot_encoder: [64, 64]            # as the teacher's: the 10 slots through one shared MLP, max-pooled
  lstm: 256
  torch_threads: 1
validation:                         # selects the archive written (the best validation)
  level: easy
  episodes: 32
  first_seed: 900000
