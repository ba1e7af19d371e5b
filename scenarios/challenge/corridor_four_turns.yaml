# Challenge (issue 14): a corridor 4.5 m wide (3 × the 1.5 m spacing) with four 90° turns, the
# leader on its centre line, the offsets fixed in the world: at every turn some places lie in
# or beyond a wall, and the robots must squeeze and wait for their places to come back.
name: corridor_four_turns
seed: 1
# 82 m of path at 0.4 m/s = 205 s, plus 75 s to settle at the exit.
sim: {dt: 0.05, duration: 280}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 24, range: 3.0}
robots:
  count: 4
  start: {random: {region: [[-11.5, -1.6], [-6.0, 1.6]], min_separation: 1.2}}
formation:
  shape: diamond
  spacing: 1.5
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
  path: [[-8, 0], [10, 0], [10, 14], [26, 14], [26, -2], [44, -2]]
  speed: 0.4
obstacles:
  - name: left wall
    wall: {points: [[-12, 2.25], [7.75, 2.25], [7.75, 16.25], [28.25, 16.25], [28.25, 0.25], [40, 0.25]]}
  - name: right wall
    wall: {points: [[-12, -2.25], [12.25, -2.25], [12.25, 11.75], [23.75, 11.75], [23.75, -4.25], [40, -4.25]]}
output: {trajectory_every: 20, convergence_tolerance: 0.1}
expect:
  collisions.robot_obstacle: 0
  formation_error.final: {max: 0.1}
