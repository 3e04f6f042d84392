# A small world for the `pitch_forward.csv` demo flight: the drone passes between two columns,
# then a ball thrown from the right crosses its path.
format: dodgebench-scenario/1
name: gate_and_ball
environment: none
bounds: {min: [-5, -10, 0], max: [65, 10, 10]}
start: {position: [0, 0, 1]}
goal: {x: 60}
time_limit_s: 30
obstacles:
  - id: column_left
    shape: {type: cylinder, radius: 0.15, length: 3}
    pose: {position: [5.5, 0.8, 1.5]}
    motion: {type: static}
  - id: column_right
    shape: {type: cylinder, radius: 0.15, length: 3}
    pose: {position: [5.5, -0.8, 1.5]}
    motion: {type: static}
  - id: shelf
    shape: {type: box, size: [4, 0.6, 2]}
    pose: {position: [8, 4, 1]}
    motion: {type: static}
  - id: ball
    shape: {type: sphere, radius: 0.15}
    pose: {position: [10.4, -6, 0.3]}
    motion: {type: ballistic, launch_time: 1.5, velocity: [0, 6, 5.34], before_launch: hold}
