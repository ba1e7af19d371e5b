# Crossing (issue 25, docs/safety.md "Crossing"): a 4 x 4 grid at 1.5 m turned in place by 180 degrees.
# Written by scenarios/crossing/generate.py; do not edit by hand.
name: grid_turn16
sim: {dt: 0.02, duration: 142}
robot:
  radius: 0.2
  mass: 1.0
  handle_length: 0.1
  sensor: {rays: 16, range: 3.0}
robots:
  count: 16
  start:
    - [2.25, 2.25, -2.356194]
    - [0.75, 2.25, -1.892547]
    - [-0.75, 2.25, -1.249046]
    - [-2.25, 2.25, -0.785398]
    - [2.25, 0.75, -2.819842]
    - [0.75, 0.75, -2.356194]
    - [-0.75, 0.75, -0.785398]
    - [-2.25, 0.75, -0.321751]
    - [2.25, -0.75, 2.819842]
    - [0.75, -0.75, 2.356194]
    - [-0.75, -0.75, 0.785398]
    - [-2.25, -0.75, 0.321751]
    - [2.25, -2.25, 2.356194]
    - [0.75, -2.25, 1.892547]
    - [-0.75, -2.25, 1.249046]
    - [-2.25, -2.25, 0.785398]
formation:
  shape: offsets
  neighbors: none
  frame: world
  offsets:
    - [-2.25, -2.25]
    - [-0.75, -2.25]
    - [0.75, -2.25]
    - [2.25, -2.25]
    - [-2.25, -0.75]
    - [-0.75, -0.75]
    - [0.75, -0.75]
    - [2.25, -0.75]
    - [-2.25, 0.75]
    - [-0.75, 0.75]
    - [0.75, 0.75]
    - [2.25, 0.75]
    - [-2.25, 2.25]
    - [-0.75, 2.25]
    - [0.75, 2.25]
    - [2.25, 2.25]
controller:
  type: potential
  safety: {enabled: true}
leader: {position: [0, 0]}
output: {trajectory_every: 25, convergence_tolerance: 0.3, arrival_window: 2}
expect:
  arrived: 1
  collisions.robot_robot: 0
  collisions.robot_obstacle: 0
