# Challenge (issue 14): a 20-robot V (half-angle 35°, 2 m spacing) formed by the formation-graph
# law from random starts, on a minimally rigid graph (neighbors: rigid). The law controls only
# distances: a wrong (folded) shape can satisfy every edge, which the Procrustes shape error
# sees and the edge error does not.
name: graph_v20
seed: 1
sim: {dt: 0.05, duration: 150}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  sensor: {rays: 24, range: 3.0}
robots:
  count: 20
  start: {random: {region: [[-12, -12], [12, 12]], min_separation: 2.0}}
formation:
  shape: v
  spacing: 2.0
  angle_deg: 35
  neighbors: rigid
controller:
  type: graph
  u_max: 1.0
  lambda1: 0.4
  # The safe configuration, which the expect: claims are for. `formsim challenge` runs
  # the file with each layer off and on (docs/safety.md, "The challenge table").
  safety: {enabled: true}
leader: {position: [0, 0]}
output: {trajectory_every: 20, convergence_tolerance: 0.1}
expect:
  collisions.robot_obstacle: 0
