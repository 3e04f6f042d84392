# The forest environment (assets/environments/forest.glb) with level "medium" obstacles: 50 scenarios from
# the frozen test seed range. Never train on these.
format: dodgebench-suite/1
name: forest-medium
version: 1
split: test
description: forest environment, level medium
scenarios:
  - generate: {level: medium, environment: forest, first_seed: 1000000, count: 50}
