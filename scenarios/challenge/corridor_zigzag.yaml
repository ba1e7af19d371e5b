# Challenge (issue 14): a zig-zag corridor 6 m wide (2.5 × the 2.4 m spacing) with six 45°
# turns, offsets turning with the leader (frame: leader): nine robots in a 3 × 3 grid.
name: corridor_zigzag
seed: 1
# About 67 m of path at 0.35 m/s = 190 s, plus 80 s to settle.
sim: {dt: 0.05, duration: 270}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 24, range: 3.0}
robots:
  count: 9
  start: {random: {region: [[-11.5, -2.4], [-4.0, 2.4]], min_separation: 1.3}}
formation:
  shape: grid
  spacing: 2.4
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
  path: [[-7, 0], [6, 0], [14, 8], [22, 0], [30, 8], [38, 0], [52, 0]]
  speed: 0.35
obstacles:
  - name: left wall
    wall: {points: [[-12, 3], [4.7574, 3], [14, 12.243], [22, 4.2426], [30, 12.243], [39.243, 3], [48, 3]]}
  - name: right wall
    wall: {points: [[-12, -3], [7.2426, -3], [14, 3.7574], [22, -4.2426], [30, 3.7574], [36.757, -3], [48, -3]]}
output: {trajectory_every: 20, convergence_tolerance: 0.1}
expect:
  collisions.robot_obstacle: 0
  formation_error.final: {max: 0.1}
