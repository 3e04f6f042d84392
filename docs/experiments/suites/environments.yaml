# Environment scenarios for choosing builtin:lookahead's fan: training seeds 500000..500024 of
# easy, medium and hard in each of the four environments (disjoint from the test suites, the
# other tuning suites and the trainers' seeds).
format: dodgebench-suite/1
name: planner-environments
version: 1
split: train
description: the four environments, easy, medium and hard, training seeds 500000..500024
scenarios:
  - generate: {level: easy, environment: warehouse, first_seed: 500000, count: 25}
  - generate: {level: medium, environment: warehouse, first_seed: 500000, count: 25}
  - generate: {level: hard, environment: warehouse, first_seed: 500000, count: 25}
  - generate: {level: easy, environment: street, first_seed: 500000, count: 25}
  - generate: {level: medium, environment: street, first_seed: 500000, count: 25}
  - generate: {level: hard, environment: street, first_seed: 500000, count: 25}
  - generate: {level: easy, environment: forest, first_seed: 500000, count: 25}
  - generate: {level: medium, environment: forest, first_seed: 500000, count: 25}
  - generate: {level: hard, environment: forest, first_seed: 500000, count: 25}
  - generate: {level: easy, environment: wasteland, first_seed: 500000, count: 25}
  - generate: {level: medium, environment: wasteland, first_seed: 500000, count: 25}
  - generate: {level: hard, environment: wasteland, first_seed: 500000, count: 25}
