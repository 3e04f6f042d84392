# Training scenarios: every level in the open field and in every environment, from seeds below
# the test range (a suite with split 'train' cannot reach it). A curriculum picks entries.
format: dodgebench-suite/1
name: train
version: 1
split: train
description: training seeds 0 .. 99999 of every level x environment
scenarios:
  - generate: {level: easy, environment: none, first_seed: 0, count: 100000}
  - generate: {level: easy, environment: warehouse, first_seed: 0, count: 100000}
  - generate: {level: easy, environment: street, first_seed: 0, count: 100000}
  - generate: {level: easy, environment: forest, first_seed: 0, count: 100000}
  - generate: {level: easy, environment: wasteland, first_seed: 0, count: 100000}
  - generate: {level: medium, environment: none, first_seed: 0, count: 100000}
  - generate: {level: medium, environment: warehouse, first_seed: 0, count: 100000}
  - generate: {level: medium, environment: street, first_seed: 0, count: 100000}
  - generate: {level: medium, environment: forest, first_seed: 0, count: 100000}
  - generate: {level: medium, environment: wasteland, first_seed: 0, count: 100000}
  - generate: {level: hard, environment: none, first_seed: 0, count: 100000}
  - generate: {level: hard, environment: warehouse, first_seed: 0, count: 100000}
  - generate: {level: hard, environment: street, first_seed: 0, count: 100000}
  - generate: {level: hard, environment: forest, first_seed: 0, count: 100000}
  - generate: {level: hard, environment: wasteland, first_seed: 0, count: 100000}
