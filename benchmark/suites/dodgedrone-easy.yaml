# Open field like the DodgeDrone challenge, level "easy" (assets/levels/easy.yaml): 100 scenarios
# from the frozen test seed range. Never train on these.
format: dodgebench-suite/1
name: dodgedrone-easy
version: 1
split: test
description: open field, level easy, DodgeDrone's evaluation start (hover at (0, 0, 1))
scenarios:
  - generate: {level: easy, environment: none, first_seed: 1000000, count: 100}
