# The student: an MLP feeding a 256-unit LSTM (observation student-v1: no obstacle velocities),
# trained from the teacher by DAgger: whole episodes are flown by the teacher (probability beta,
# halved each iteration) or by the student, the teacher labels every state visited, and the
# student learns on the aggregate by truncated back-propagation through time over consecutive
# 50-step chunks of each episode, its memory carried across chunks and reset at episode starts.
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
  curriculum:
    - levels: [{level: easy, weight: 0.5}, {level: medium, weight: 0.5}]   # the teacher's last stage
dagger:
  iterations: 10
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
  level: easy
  episodes: 32
  first_seed: 900000
