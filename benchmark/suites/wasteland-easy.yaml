# The wasteland environment (assets/environments/wasteland.glb) with level "easy" obstacles: 50 scenarios from
# the frozen test seed range. Never train on these.
format: dodgebench-suite/1
name: wasteland-easy
version: 1
split: test
description: wasteland environment, level easy
scenarios:
  - generate: {level: easy, environment: wasteland, first_seed: 1000000, count: 50}
