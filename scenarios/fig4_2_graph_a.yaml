# Thesis Fig. 4.2: seven vehicles under the formation-graph controller (eq. 4.9-4.11) from a random start; fig4_2_graph_b.yaml is the same from another start, which ends at another place and orientation.
name: fig4_2_graph_a
# Random starts are drawn from this seed. Seed 4 forms without contacts (the law has no repulsion between non-neighbours, docs/model.md §5; on other seeds robots can jam while passing each other).
seed: 4
# 50 Hz; the bounded law (‖u‖ ≤ ū = 1 m/s²) moves robots at most a few cm a step.
sim: {dt: 0.02, duration: 200}
robot: {radius: 0.4, mass: 1.0, handle_length: 0.2}
robots:
  count: 7
  # "initial positions set randomly": a 30 m square around the origin, starts at least 3 m apart.
  start: {random: {region: [[-15, -15], [15, 15]], min_separation: 3.0}}
formation:
  shape: triangle
  spacing: 3.0         # m between neighbours
  # default neighbours of a triangle: the triangulated lattice, minimally rigid (2n − 3 = 11 edges)
controller:
  type: graph
  u_max: 1.0           # ū [m/s²]: a gentle bound for a 1 kg lab robot
  lambda1: 0.5
# The graph controller constrains distances only; the leader is not used by it (the
# formation's place and orientation come from the starts, Fig. 4.2).
leader: {position: [0, 0]}
output: {trajectory_every: 10, convergence_tolerance: 0.03}
expect:
  max_relative_edge_error: {max: 0.01}   # every edge within 1 % of its desired distance
