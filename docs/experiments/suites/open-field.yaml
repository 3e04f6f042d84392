# Open-field scenarios for choosing builtin:reactive's slot count: training seeds 50000..50039
# of medium and hard (disjoint from the test suites and the trainers' seeds).
format: dodgebench-suite/1
name: planner-open-field
version: 1
split: train
description: open-field medium and hard, training seeds 50000..50039
scenarios:
  - generate: {level: medium, environment: none, first_seed: 50000, count: 40}
  - generate: {level: hard, environment: none, first_seed: 50000, count: 40}
