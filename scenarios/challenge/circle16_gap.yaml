# Challenge (issue 14): a 16-robot circle 8 m across through a 4 m gap (half its diameter) in
# a thin wall 30 m long, then re-forming on the far side.
name: circle16_gap
seed: 1
# 40 m at 0.3 m/s = 133 s, plus 100 s to re-form.
sim: {dt: 0.05, duration: 235}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 24, range: 3.0}
robots:
  count: 16
  start: {random: {region: [[-19, -6], [-9, 6]], min_separation: 1.5}}
formation:
  shape: circle
  radius: 4.0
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
  path: [[-14, 0], [26, 0]]
  speed: 0.3
obstacles:
  - name: upper wall
    box: {center: [0, 9.5], size: [0.6, 15]}
  - name: lower wall
    box: {center: [0, -9.5], size: [0.6, 15]}
output: {trajectory_every: 20, convergence_tolerance: 0.1}
expect:
  collisions.robot_obstacle: 0
  formation_error.final: {max: 0.1}
