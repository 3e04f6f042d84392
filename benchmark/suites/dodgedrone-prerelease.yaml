# The DodgeDrone organisers' own pre-release hard scene (scenes/NOTICE.md), imported with
# DodgeDrone's recorded playback (one trajectory row per 0.02 s). A test scene: never train on it.
format: dodgebench-suite/1
name: dodgedrone-prerelease
version: 1
split: test
description: the organisers' pre-release hard scene (988 static + 132 moving spheres)
scenarios:
  - file: scenes/dodgedrone-prerelease-hard.yaml
