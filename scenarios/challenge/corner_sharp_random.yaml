# Challenge (issue 14): random starts before a sharp corner: the leader runs east along a long
# block's south face, then turns 135° back to the north-west round its east end. Six robots in
# a 2 × 3 diamond start at random behind it.
name: corner_sharp_random
seed: 1
# About 52 m at 0.35 m/s = 149 s, plus 100 s to settle.
sim: {dt: 0.05, duration: 250}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 24, range: 3.0}
robots:
  count: 6
  start: {random: {region: [[-30, -12], [-20, -5]], min_separation: 1.8}}
formation:
  shape: diamond
  spacing: 2.5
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
  path: [[-18, -5], [14, -5], [4, 8]]
  speed: 0.35
obstacles:
  - name: block
    polygon: {points: [[-12, -1.5], [8, -1.5], [2, 5], [-12, 5]]}
output: {trajectory_every: 20, convergence_tolerance: 0.1}
expect:
  collisions.robot_obstacle: 0
  formation_error.final: {max: 0.1}
