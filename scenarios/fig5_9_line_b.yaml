# Thesis Fig. 5.9 (b): five vehicles form a line from a random start under the formation-graph controller (two starts: fig5_9_line_a.yaml and fig5_9_line_b.yaml).
name: fig5_9_line_b
# Random starts are drawn from this seed. Seeds 1 and 2 form without contacts.
seed: 2
# 50 Hz; the bounded law (‖u‖ ≤ ū = 1 m/s²) moves robots at most a few cm a step.
sim: {dt: 0.02, duration: 200}
robot: {radius: 0.4, mass: 1.0, handle_length: 0.2}
robots:
  count: 5
  # "initial positions set randomly": a 30 m square around the origin, starts at least 3 m apart.
  start: {random: {region: [[-15, -15], [15, 15]], min_separation: 3.0}}
formation:
  shape: line
  spacing: 3.0         # m between neighbours
  # Neighbours: the chain (each to the ones beside it). A line is never rigid in the plane
  # (collinear points); the loader warns, and only the chain's distances are checked.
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
