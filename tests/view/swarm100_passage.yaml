# The size target of `formsim view` (issue 15): 100 robots for 14,000 steps, every step
# recorded (280 s at dt = 0.02 s, trajectory_every 1): 1.4 million poses in trajectory.csv.
# A 10 × 10 grid (18 m across) squeezes through the thesis's 10 m passage (fig5_6_passage),
# so there are contacts to see. Not a test: the command that measures the page is in
# docs/outputs.md ("view.html").
name: swarm100_passage
seed: 1
sim: {dt: 0.02, duration: 280}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 16, range: 3.0}
robots:
  count: 100
  start:
    random:
      region: [[-45, -12], [-25, 12]]
      min_separation: 1.2
      heading_deg: 0
formation:
  shape: grid
  spacing: 2.0
  frame: world
controller:
  type: potential
  k_vl: 0.1
  k_iv: 0.05
  k_ob: 2.0
  k_f: 0.6
  rotate_obstacle_force: true
  saturation: 1.0
leader:
  path: [[-35, 0], [35, 0], [50, 12]]
  speed: 0.3
obstacles:
  - name: upper
    box: {center: [10, 9], size: [20, 8]}
  - name: lower
    box: {center: [10, -9], size: [20, 8]}
output:
  trajectory_every: 1
  convergence_tolerance: 0.1
