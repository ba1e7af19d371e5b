# Thesis Fig. 5.7: seven vehicles form a V from random starts under the formation-graph controller. λ1 = 0.8 weights the structure over damping: the V's thin triangles converge slowly (about 3 minutes at λ1 = 0.5, about 1 at 0.8).
name: fig5_7_v
# Random starts are drawn from this seed. Robots touch while forming on most seeds (no repulsion between non-neighbours); the V still forms on seeds 1-12.
seed: 3
# 50 Hz; the bounded law (‖u‖ ≤ ū = 1 m/s²) moves robots at most a few cm a step.
sim: {dt: 0.02, duration: 200}
robot: {radius: 0.4, mass: 1.0, handle_length: 0.2}
robots:
  count: 7
  # "initial positions set randomly": a 30 m square around the origin, starts at least 3 m apart.
  start: {random: {region: [[-15, -15], [15, 15]], min_separation: 3.0}}
formation:
  shape: v
  spacing: 3.0         # m between neighbours along each arm
  angle_deg: 45        # half-angle of the V
  # A V's chain of neighbours is not rigid; 'rigid' adds the shortest pairs that raise the
  # rigidity rank until it is 2n − 3, so the V keeps its angle.
  neighbors: rigid
controller:
  type: graph
  u_max: 1.0           # ū [m/s²]: a gentle bound for a 1 kg lab robot
  lambda1: 0.8
# The graph controller constrains distances only; the leader is not used by it (the
# formation's place and orientation come from the starts, Fig. 4.2).
leader: {position: [0, 0]}
output: {trajectory_every: 10, convergence_tolerance: 0.03}
expect:
  max_relative_edge_error: {max: 0.01}   # every edge within 1 % of its desired distance
