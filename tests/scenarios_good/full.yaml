# Every key of the format given once (tests/tools/test_scenario_loader.cpp checks each value).
# 12 robots in a circle follow a leader through a passage between two boxes (thesis Fig. 5.6).
name: passage_full
seed: 7
sim:
  dt: 0.02
  duration: 90
  velocity_iterations: 10
  position_iterations: 4
robot:
  radius: 0.35
  mass: 2.0
  handle_length: 0.25
  chassis: disk
  max_force: 500
  max_torque: 250
  max_lateral_impulse: 50
  sensor: {rays: 32, range: 4.0, noise: 0.01}
robots:
  count: 12
  start:
    random:
      region: [[-30, -10], [-15, 10]]
      min_separation: 1.5
      heading_deg: 90
formation:
  shape: circle
  radius: 6.0
  neighbors: [[1, 11], [2, 0], [3, 1], [4, 2], [5, 3], [6, 4], [7, 5], [8, 6], [9, 7], [10, 8], [11, 9], [0, 10]]
  frame: world
controller:
  type: potential
  k_vl: 0.05
  k_iv: 0.02
  k_ob: 2.0
  k_f: 0.4
  rotate_obstacle_force: false
  saturation: 1.5
  saturation_mode: componentwise
  damping: relative
  leader_feedforward: true
  avoid_robots: {enabled: true, radius: 1.2, gain: 0.3}
leader:
  path: [[-20, 0], [0, 0], [40, 0]]
  speed: 0.4
  start_time: 5
obstacles:
  - name: upper
    box: {center: [10, 7], size: [20, 4], angle_deg: 0}
  - name: lower
    box: {center: [10, -7], size: [20, 4], angle: 0.0}
  - circle: {center: [30, 12], radius: 1.5}
  - polygon: {points: [[20, 15], [22, 15], [21, 17]]}
  - wall: {points: [[-40, -20], [60, -20], [60, 20], [-40, 20]], closed: true}
output:
  trajectory_every: 5
  convergence_tolerance: 0.2
  frames: true
  fps: 25
  speedup: 4
  size: [640, 360]
  video: true
  follow: true
  rays: true
  trail: 10
  plots: true
expect:
  collisions.robot_obstacle: 0
  formation_error.final: {max: 0.5}
  shape_error.final: {min: 0, max: 0.25}
