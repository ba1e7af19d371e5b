# Challenge (issue 14): a dense field of 40 thin trees (radius 0.25-0.6 m, at least 1.9 m of
# free ground between two: a robot 0.8 m across passes between any two), the leader's path
# through it and out, twelve robots in a 3 × 4 diamond 2 m apart with offsets turning with
# the leader.
name: trees_dense
seed: 1
# 56 m at 0.3 m/s = 187 s, plus 90 s to settle.
sim: {dt: 0.05, duration: 280}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 24, range: 3.0}
robots:
  count: 12
  start: {random: {region: [[-16, -6], [-5, 6]], min_separation: 1.5}}
formation:
  shape: diamond
  spacing: 2.0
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
  path: [[-8, 0], [48, 0]]
  speed: 0.3
obstacles:
  - circle: {center: [28.5, -8.1], radius: 0.36}
  - circle: {center: [3.3, 6.2], radius: 0.49}
  - circle: {center: [1.5, 9.6], radius: 0.59}
  - circle: {center: [23.5, 2.3], radius: 0.31}
  - circle: {center: [6.8, -5.2], radius: 0.26}
  - circle: {center: [18.7, 2.8], radius: 0.42}
  - circle: {center: [35.9, 9.9], radius: 0.54}
  - circle: {center: [25.5, -3.7], radius: 0.33}
  - circle: {center: [10.4, -8.6], radius: 0.52}
  - circle: {center: [14.4, 6.9], radius: 0.39}
  - circle: {center: [34.5, 6.9], radius: 0.25}
  - circle: {center: [7.5, 8.2], radius: 0.41}
  - circle: {center: [35.3, -2.1], radius: 0.28}
  - circle: {center: [22.7, 5.6], radius: 0.34}
  - circle: {center: [3.1, -3.3], radius: 0.59}
  - circle: {center: [3.6, -8.8], radius: 0.53}
  - circle: {center: [6.4, 1.2], radius: 0.41}
  - circle: {center: [6.9, 4.6], radius: 0.30}
  - circle: {center: [23.2, -7.7], radius: 0.40}
  - circle: {center: [28.9, -3.9], radius: 0.56}
  - circle: {center: [7.6, -2.1], radius: 0.55}
  - circle: {center: [11.8, -4.1], radius: 0.28}
  - circle: {center: [3.2, 1.7], radius: 0.34}
  - circle: {center: [21.6, -2.6], radius: 0.41}
  - circle: {center: [31.2, -6.3], radius: 0.30}
  - circle: {center: [25.9, -8.6], radius: 0.33}
  - circle: {center: [20.1, 7.0], radius: 0.47}
  - circle: {center: [32.1, 9.6], radius: 0.48}
  - circle: {center: [25.2, 9.3], radius: 0.26}
  - circle: {center: [11.5, 10.0], radius: 0.28}
  - circle: {center: [26.5, 4.1], radius: 0.53}
  - circle: {center: [28.5, 7.3], radius: 0.45}
  - circle: {center: [17.3, -5.4], radius: 0.49}
  - circle: {center: [32.6, 3.2], radius: 0.40}
  - circle: {center: [32.1, -3.5], radius: 0.48}
  - circle: {center: [16.4, -9.5], radius: 0.54}
  - circle: {center: [6.4, -9.8], radius: 0.42}
  - circle: {center: [12.4, 3.9], radius: 0.43}
  - circle: {center: [29.5, 2.8], radius: 0.50}
  - circle: {center: [34.2, -8.3], radius: 0.33}
output: {trajectory_every: 20, convergence_tolerance: 0.1}
expect:
  collisions.robot_obstacle: 0
  formation_error.final: {max: 0.1}
