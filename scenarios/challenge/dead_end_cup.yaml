# Challenge (issue 14): robots start inside a U-shaped cup (a dead end) whose open side faces
# away from the leader. The thesis's potential law pulls every robot straight at its place,
# through the cup's bottom: each one stops against it (a local minimum of the potential). A way
# out must first lead away from the goal, round the cup's rim.
name: dead_end_cup
seed: 1
sim: {dt: 0.05, duration: 220}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 24, range: 3.0}
robots:
  count: 4
  # Inside the cup (x in [-6, 0], y in [-3.5, 3.5], open to the west), random positions.
  start: {random: {region: [[-5.0, -2.5], [-1.2, 2.5]], min_separation: 1.6}}
formation:
  shape: diamond
  spacing: 2.0
  frame: world
controller:
  type: potential
  k_vl: 0.1
  k_iv: 0.05
  k_ob: 1.0
  k_f: 0.6
  rotate_obstacle_force: false
  saturation: 1.0
  # The safe configuration, which the expect: claims are for. `formsim challenge` runs
  # the file with each layer off and on (docs/safety.md, "The challenge table").
  safety: {enabled: true}
  escape: {enabled: true, settle_radius: 3.0}  # settle within the sensor range
leader:
  # East of the cup's bottom, moving further east, then stopping.
  path: [[6, 0], [16, 0]]
  speed: 0.3
obstacles:
  - name: cup
    wall: {points: [[-6.5, 4.0], [0.5, 4.0], [0.5, -4.0], [-6.5, -4.0]]}
output: {trajectory_every: 20, convergence_tolerance: 0.1}
expect:
  collisions.robot_obstacle: 0
  formation_error.final: {max: 0.1}
