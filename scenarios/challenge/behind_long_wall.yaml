# Challenge (issue 14): the robots start behind a long wall (24 m, thin) with the leader on
# its far side; the straight line from each robot to its place crosses the wall, so the
# thesis's law holds them against it. The way round is 12 m or more to either end.
name: behind_long_wall
seed: 1
# 20 m at 0.3 m/s = 67 s; the detour of up to 30 m takes the rest.
sim: {dt: 0.05, duration: 220}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 24, range: 3.0}
robots:
  count: 6
  start: {random: {region: [[-6, -8], [6, -2]], min_separation: 1.6}}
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
  path: [[0, 5], [0, 25]]
  speed: 0.3
obstacles:
  - name: wall
    wall: {points: [[-12, 0], [12, 0]]}
output: {trajectory_every: 20, convergence_tolerance: 0.1}
expect:
  collisions.robot_obstacle: 0
  formation_error.final: {max: 0.1}
