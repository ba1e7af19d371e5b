# Challenge (issue 14): a 20-robot 4 × 5 grid (2.2 m spacing) formed by the formation-graph law
# from random starts scattered among four pillars, on the grid's lattice edges made rigid.
name: graph_grid20_pillars
seed: 1
sim: {dt: 0.05, duration: 150}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 24, range: 3.0}
robots:
  count: 20
  start: {random: {region: [[-14, -14], [14, 14]], min_separation: 2.2}}
formation:
  shape: grid
  spacing: 2.2
  columns: 4
  neighbors: rigid
controller:
  type: graph
  u_max: 1.0
  lambda1: 0.4
  # The safe configuration, which the expect: claims are for. `formsim challenge` runs
  # the file with each layer off and on (docs/safety.md, "The challenge table").
  safety: {enabled: true}
leader: {position: [0, 0]}
obstacles:
  - circle: {center: [-9, -9], radius: 1.0}
  - circle: {center: [9, -9], radius: 1.0}
  - circle: {center: [-9, 9], radius: 1.0}
  - circle: {center: [9, 9], radius: 1.0}
output: {trajectory_every: 20, convergence_tolerance: 0.1}
expect:
  collisions.robot_obstacle: 0
