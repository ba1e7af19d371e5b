# Thesis Fig. 5.1-5.3: six vehicles from arbitrary starts flock into a diamond around a
# (here stationary) virtual leader, with the thesis's own gains.
name: fig5_1_diamond
# Random starts are drawn from this seed. The thesis's law has no repulsion between robots
# (its open problem, docs/model.md §5), so on some seeds two robots touch while the diamond
# forms; seed 14 is one of the 6 of seeds 1-30 in which forming needs no contact (the claim
# checked here is the formation, which forms on every one of those 30 seeds).
seed: 14
# 50 Hz is ten times faster than the slowest closed-loop pole (k_vl = 0.01 1/s² → 0.1 rad/s);
# 300 s leaves the thesis's slow gains time to settle to millimetres (they need ~120 s from 30 m).
sim: {dt: 0.02, duration: 300}
robot:
  radius: 0.4          # a small lab robot; far below the 6 m spacing
  mass: 1.0
  handle_length: 0.2   # L: half the radius ahead of the axle
robots:
  count: 6
  # "arbitrary initial positions": a 30 m × 60 m region 15-45 m left of the leader.
  start: {random: {region: [[-45, -30], [-15, 30]], min_separation: 4.0}}
formation:
  shape: diamond       # apex, two pairs, apex: the thesis's diamond of six
  spacing: 6.0         # m: a diamond about 16 m long, the scale of the thesis's plots (±15 m)
controller:
  type: potential
  k_vl: 0.01           # the thesis's gains (ch. 5)
  k_iv: 0.005
  k_f: 0.2
  # No obstacles here, so k_ob and the rotation do nothing; saturation stays off as in
  # the thesis's run.
leader: {position: [0, 0]}
output: {trajectory_every: 10, convergence_tolerance: 0.1}
expect:
  formation_error.final: {max: 0.1}     # the diamond forms around the leader
  shape_error.final: {max: 0.1}
  converged_time: {max: 200}
