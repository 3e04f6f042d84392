# The warehouse environment (assets/environments/warehouse.glb) with level "hard" obstacles: 50 scenarios from
# the frozen test seed range. Never train on these.
format: dodgebench-suite/1
name: warehouse-hard
version: 1
split: test
description: warehouse environment, level hard
scenarios:
  - generate: {level: hard, environment: warehouse, first_seed: 1000000, count: 50}
