# Thesis Fig. 5.8 (b): a square from a random start under the formation-graph controller (two starts: fig5_8_square_a.yaml and fig5_8_square_b.yaml).
name: fig5_8_square_b
# Random starts are drawn from this seed. Seeds 1 and 3 converge; of seeds 1-12, 4 stop in an undesired equilibrium of the distance-only law (edge error 1.8 m), a known property of distance-based formation control.
seed: 3
# 50 Hz; the bounded law (‖u‖ ≤ ū = 1 m/s²) moves robots at most a few cm a step.
sim: {dt: 0.02, duration: 200}
robot: {radius: 0.4, mass: 1.0, handle_length: 0.2}
robots:
  count: 4
  # "initial positions set randomly": a 30 m square around the origin, starts at least 3 m apart.
  start: {random: {region: [[-15, -15], [15, 15]], min_separation: 3.0}}
formation:
  shape: square
  spacing: 5.0         # m: side of the square
  # Both diagonals: a square with one diagonal is rigid but folds (one corner's mirror image
  # across the diagonal is the opposite corner, where the robots would jam); with both it is
  # globally rigid.
  neighbors: [[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]]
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
