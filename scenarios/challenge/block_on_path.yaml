# Challenge (issue 14): a block on the leader's path: the drawn path runs straight through a
# 6 m × 8 m block (the thesis assumes the path is clear; a user's path need not be). The
# leader is virtual and passes through; the robots cannot.
name: block_on_path
seed: 1
# 44 m at 0.3 m/s = 147 s, plus 90 s to settle beyond the block.
sim: {dt: 0.05, duration: 240}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 24, range: 3.0}
robots:
  count: 4
  start: {random: {region: [[-16, -4], [-8, 4]], min_separation: 1.6}}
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
  path: [[-12, 0], [32, 0]]
  speed: 0.3
obstacles:
  - name: block
    box: {center: [8, 0.5], size: [6, 8]}
output: {trajectory_every: 20, convergence_tolerance: 0.1}
expect:
  collisions.robot_obstacle: 0
  formation_error.final: {max: 0.1}
