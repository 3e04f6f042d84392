# The street environment (assets/environments/street.glb) with level "medium" obstacles: 50 scenarios from
# the frozen test seed range. Never train on these.
format: dodgebench-suite/1
name: street-medium
version: 1
split: test
description: street environment, level medium
scenarios:
  - generate: {level: medium, environment: street, first_seed: 1000000, count: 50}
