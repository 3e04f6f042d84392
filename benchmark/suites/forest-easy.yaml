# The forest environment (assets/environments/forest.glb) with level "easy" obstacles: 50 scenarios from
# the frozen test seed range. Never train on these.
format: dodgebench-suite/1
name: forest-easy
version: 1
split: test
description: forest environment, level easy
scenarios:
  - generate: {level: easy, environment: forest, first_seed: 1000000, count: 50}
