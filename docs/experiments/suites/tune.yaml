# Tuning scenarios for builtin:reactive: training seeds 50000..50019 (disjoint from the test
# suites and from the trainers' seeds 0..199 and 900000 up), medium level in the open field and
# in every environment, and easy in the environments. Made to choose the planner's constants
# without looking at any test suite.
format: dodgebench-suite/1
name: planner-tune
version: 1
split: train
description: 20 training seeds of medium everywhere and of easy in the four environments
scenarios:
  - generate: {level: medium, environment: none, first_seed: 50000, count: 20}
  - generate: {level: medium, environment: warehouse, first_seed: 50000, count: 20}
  - generate: {level: medium, environment: street, first_seed: 50000, count: 20}
  - generate: {level: medium, environment: forest, first_seed: 50000, count: 20}
  - generate: {level: medium, environment: wasteland, first_seed: 50000, count: 20}
  - generate: {level: easy, environment: warehouse, first_seed: 50000, count: 20}
  - generate: {level: easy, environment: forest, first_seed: 50000, count: 20}
  - generate: {level: easy, environment: wasteland, first_seed: 50000, count: 20}
