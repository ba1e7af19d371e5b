# Challenge (issue 14): the geometry leaves no way through. The leader's path crosses a wall
# 40 m long through a gap 0.6 m wide, narrower than a robot (0.8 m across); the robots start
# on the near side. The run must end with a blocked record (which robots, where, since when)
# rather than a pile-up in the gap; it is not counted in the targets.
name: gap_too_narrow
seed: 1
sim: {dt: 0.05, duration: 200}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 24, range: 3.0}
robots:
  count: 4
  start: {random: {region: [[-12, -4], [-5, 4]], min_separation: 1.6}}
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
  path: [[-4, 0], [14, 0]]
  speed: 0.3
obstacles:
  - name: upper wall
    box: {center: [0, 10.15], size: [0.4, 19.7]}
  - name: lower wall
    box: {center: [0, -10.15], size: [0.4, 19.7]}
  - name: arena
    wall: {points: [[-20, -20], [20, -20], [20, 20], [-20, 20]], closed: true}
output: {trajectory_every: 20, convergence_tolerance: 0.1}
expect:
  collisions.robot_obstacle: 0
