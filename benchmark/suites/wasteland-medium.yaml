# The wasteland environment (assets/environments/wasteland.glb) with level "medium" obstacles: 50 scenarios from
# the frozen test seed range. Never train on these.
format: dodgebench-suite/1
name: wasteland-medium
version: 1
split: test
description: wasteland environment, level medium
scenarios:
  - generate: {level: medium, environment: wasteland, first_seed: 1000000, count: 50}
