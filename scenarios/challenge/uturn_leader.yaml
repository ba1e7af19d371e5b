# Challenge (issue 14): the same kind of hairpin with the offsets turning with the leader
# (frame: leader): a seven-robot V. Through the turn every place swings 180° about the leader,
# so the robots on the inside and the outside trade sides, and the divider is between them.
name: uturn_leader
seed: 1
# 28 + 10 + 28 = 66 m at 0.35 m/s = 189 s, plus 90 s to settle.
sim: {dt: 0.05, duration: 280}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 24, range: 3.0}
robots:
  count: 7
  start: {random: {region: [[-22, -10], [-12, -2]], min_separation: 1.5}}
formation:
  shape: v
  spacing: 1.6
  frame: leader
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
  path: [[-8, -5], [20, -5], [20, 5], [-8, 5]]
  speed: 0.35
obstacles:
  - name: divider
    box: {center: [2, 0], size: [24, 0.8]}
output: {trajectory_every: 20, convergence_tolerance: 0.1}
expect:
  collisions.robot_obstacle: 0
  formation_error.final: {max: 0.1}
