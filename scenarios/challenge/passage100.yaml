# Challenge (issue 14): 100 robots in a 10 × 10 grid 2 m apart (18 m across) through a passage
# 10 m wide and 20 m long between two blocks, then re-forming beyond it.
name: passage100
seed: 1
# 70 m at 0.3 m/s = 233 s, plus 120 s to re-form.
sim: {dt: 0.05, duration: 355}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 16, range: 3.0}
robots:
  count: 100
  start: {random: {region: [[-50, -13], [-26, 13]], min_separation: 1.6}}
formation:
  shape: grid
  spacing: 2.0
  columns: 10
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
  path: [[-30, 0], [40, 0]]
  speed: 0.3
obstacles:
  - name: upper
    box: {center: [10, 11], size: [20, 12]}
  - name: lower
    box: {center: [10, -11], size: [20, 12]}
output: {trajectory_every: 50, convergence_tolerance: 0.1}
expect:
  collisions.robot_obstacle: 0
