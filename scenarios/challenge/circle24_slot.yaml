# Challenge (issue 14): a 24-robot circle 12 m across through a slot 5 m wide and 6 m long
# between two blocks, approached at an angle.
name: circle24_slot
seed: 1
# About 52 m at 0.3 m/s = 173 s, plus 110 s to re-form.
sim: {dt: 0.05, duration: 285}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 24, range: 3.0}
robots:
  count: 24
  start: {random: {region: [[-26, -16], [-12, -2]], min_separation: 1.5}}
formation:
  shape: circle
  radius: 6.0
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
  path: [[-18, -8], [-6, 0], [30, 0]]
  speed: 0.3
obstacles:
  - name: upper block
    box: {center: [3, 8.5], size: [6, 12]}
  - name: lower block
    box: {center: [3, -8.5], size: [6, 12]}
output: {trajectory_every: 20, convergence_tolerance: 0.1}
expect:
  collisions.robot_obstacle: 0
  formation_error.final: {max: 0.1}
