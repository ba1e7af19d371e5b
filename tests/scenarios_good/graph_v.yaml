# Thesis Fig. 5.7: 7 robots form a V from random starts under the formation-graph
# controller (ch. 4). The V's arm graph is a tree, so the loader warns it is not rigid;
# `neighbors: rigid` would give a minimally rigid graph instead.
name: graph_v
seed: 3
sim: {dt: 0.0166667, duration: 120}
robots:
  count: 7
  start:
    random: {region: [[-10, -10], [10, 10]], min_separation: 2.0, heading: random}
formation:
  shape: v
  spacing: 2.5
  angle_deg: 30
controller:
  type: graph
  u_max: 0.8
  lambda1: 0.6
leader:
  position: [0, 0]
output:
  convergence_tolerance: 0.1
