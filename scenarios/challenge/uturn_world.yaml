# Challenge (issue 14): a hairpin. The leader goes east along a divider 26 m long, turns round
# its end and comes back west on the other side; five robots abreast (a line 6 m wide across
# the travel direction) keep their world-frame offsets, so after the turn the line is the
# same way up and the robots must get round the divider's end to reach their places.
name: uturn_world
seed: 1
# 32 + 8 + 32 = 72 m at 0.4 m/s = 180 s, plus 90 s to settle.
sim: {dt: 0.05, duration: 270}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 24, range: 3.0}
robots:
  count: 5
  start: {random: {region: [[-22, -9], [-14, -1.5]], min_separation: 1.4}}
formation:
  shape: line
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
  path: [[-12, -4.5], [20, -4.5], [20, 4.5], [-12, 4.5]]
  speed: 0.4
obstacles:
  - name: divider
    box: {center: [3, 0], size: [26, 0.6]}
output: {trajectory_every: 20, convergence_tolerance: 0.1}
expect:
  collisions.robot_obstacle: 0
  formation_error.final: {max: 0.1}
