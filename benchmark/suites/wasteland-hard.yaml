# The wasteland environment (assets/environments/wasteland.glb) with level "hard" obstacles: 50 scenarios from
# the frozen test seed range. Never train on these.
format: dodgebench-suite/1
name: wasteland-hard
version: 1
split: test
description: wasteland environment, level hard
scenarios:
  - generate: {level: hard, environment: wasteland, first_seed: 1000000, count: 50}
