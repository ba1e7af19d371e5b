# Challenge (issue 14): a field of 18 trees (radius 0.3-0.8 m, at least 2.2 m of free ground
# between two trees; layout drawn once with a fixed seed and written out here), the leader's
# path straight through it clear of the trunks, six robots in a 2 × 3 diamond 2.5 m apart.
# A tree between a robot and its place holds it with the thesis's law (a local minimum).
name: trees_sparse
seed: 1
# 50 m at 0.3 m/s = 167 s, plus 80 s to settle.
sim: {dt: 0.05, duration: 250}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 24, range: 3.0}
robots:
  count: 6
  start: {random: {region: [[-14, -5], [-6, 5]], min_separation: 1.6}}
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
  path: [[-8, 0], [42, 0]]
  speed: 0.3
obstacles:
  - circle: {center: [9.7, -6.3], radius: 0.63}
  - circle: {center: [13.0, -7.7], radius: 0.35}
  - circle: {center: [12.7, 5.9], radius: 0.36}
  - circle: {center: [6.7, 2.3], radius: 0.77}
  - circle: {center: [17.3, -1.9], radius: 0.79}
  - circle: {center: [1.4, 6.5], radius: 0.44}
  - circle: {center: [4.3, -6.9], radius: 0.45}
  - circle: {center: [24.5, -5.7], radius: 0.59}
  - circle: {center: [23.8, 3.6], radius: 0.42}
  - circle: {center: [20.0, 4.8], radius: 0.59}
  - circle: {center: [25.2, 8.0], radius: 0.54}
  - circle: {center: [19.9, -7.9], radius: 0.65}
  - circle: {center: [19.4, 8.9], radius: 0.71}
  - circle: {center: [8.5, -2.1], radius: 0.63}
  - circle: {center: [11.8, -1.8], radius: 0.35}
  - circle: {center: [1.6, -9.0], radius: 0.38}
  - circle: {center: [3.0, -2.5], radius: 0.31}
  - circle: {center: [16.3, -8.5], radius: 0.56}
output: {trajectory_every: 20, convergence_tolerance: 0.1}
expect:
  collisions.robot_obstacle: 0
  formation_error.final: {max: 0.1}
