# Crossing (issue 25, docs/safety.md "Crossing"): 16 robots on a circle 10 m across swap with their antipodes.
# Written by scenarios/crossing/generate.py; do not edit by hand.
name: swap16
sim: {dt: 0.02, duration: 200}
robot:
  radius: 0.2
  mass: 1.0
  handle_length: 0.1
  sensor: {rays: 16, range: 3.0}
robots:
  count: 16
  start:
    - [-5, 0, 0]
    - [-4.619398, -1.913417, 0.392699]
    - [-3.535534, -3.535534, 0.785398]
    - [-1.913417, -4.619398, 1.178097]
    - [0, -5, 1.570796]
    - [1.913417, -4.619398, 1.963495]
    - [3.535534, -3.535534, 2.356194]
    - [4.619398, -1.913417, 2.748894]
    - [5, 0, 3.141593]
    - [4.619398, 1.913417, -2.748894]
    - [3.535534, 3.535534, -2.356194]
    - [1.913417, 4.619398, -1.963495]
    - [0, 5, -1.570796]
    - [-1.913417, 4.619398, -1.178097]
    - [-3.535534, 3.535534, -0.785398]
    - [-4.619398, 1.913417, -0.392699]
formation:
  shape: offsets
  neighbors: none
  frame: world
  offsets:
    - [5, 0]
    - [4.619398, 1.913417]
    - [3.535534, 3.535534]
    - [1.913417, 4.619398]
    - [0, 5]
    - [-1.913417, 4.619398]
    - [-3.535534, 3.535534]
    - [-4.619398, 1.913417]
    - [-5, 0]
    - [-4.619398, -1.913417]
    - [-3.535534, -3.535534]
    - [-1.913417, -4.619398]
    - [0, -5]
    - [1.913417, -4.619398]
    - [3.535534, -3.535534]
    - [4.619398, -1.913417]
controller:
  type: potential
  safety: {enabled: true}
leader: {position: [0, 0]}
output: {trajectory_every: 25, convergence_tolerance: 0.3, arrival_window: 2}
expect:
  arrived: 1
  collisions.robot_robot: 0
  collisions.robot_obstacle: 0
