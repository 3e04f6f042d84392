# Open-field scenarios for choosing builtin:lookahead's constants: training seeds 500000..500099 of
# medium and hard (disjoint from the test suites, the other tuning suites and the trainers' seeds).
format: dodgebench-suite/1
name: planner-fast
version: 1
split: train
description: open-field medium and hard, training seeds 500000..500099
scenarios:
  - generate: {level: medium, environment: none, first_seed: 500000, count: 100}
  - generate: {level: hard, environment: none, first_seed: 500000, count: 100}
