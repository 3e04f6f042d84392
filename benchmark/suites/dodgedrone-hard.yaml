# Open field like the DodgeDrone challenge, level "hard" (assets/levels/hard.yaml): 100 scenarios
# from the frozen test seed range. Never train on these.
format: dodgebench-suite/1
name: dodgedrone-hard
version: 1
split: test
description: open field, level hard, DodgeDrone's evaluation start (hover at (0, 0, 1))
scenarios:
  - generate: {level: hard, environment: none, first_seed: 1000000, count: 100}
