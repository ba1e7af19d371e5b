# Beyond the thesis (issue 8): the corner of Fig. 5.5 (scenarios/fig5_5b_corner_rotation.yaml)
# from RANDOM starts behind the leader's first point, so that each seed is a different run.
# docs/beyond.md sweeps it over 100 seeds with controller.rotate_obstacle_force false and true
# (success: no collision and the formation recovered, converged_time not null).
name: corner_random
seed: 1
# 50 Hz resolves the fastest motion here (sliding along the wall at ~1-2 m/s moves 2-4 cm a
# step, far below the 3 m sensing range); 320 s = the 78 m path at 0.4 m/s plus 120 s to
# settle (the random starts are up to 14 m behind their places).
sim: {dt: 0.02, duration: 320}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  # 24 rays 15° apart: at the 3 m range neighbouring rays are 0.8 m apart, about one chassis
  # diameter, so no wall corner slips between two rays unseen.
  sensor: {rays: 24, range: 3.0}
robots:
  count: 6
  # A 10 m × 10 m region behind the leader's first point (-30, -5), its east edge 4 m behind
  # it, clear of the wall (y ≤ 0); robots at least 2 m apart, random headings.
  start: {random: {region: [[-44, -10], [-34, 0]], min_separation: 2.0}}
formation:
  shape: diamond
  spacing: 3.0         # m: 8 m long; the rear robot's place passes through the wall after the turn
  frame: world         # the thesis's constant offsets d_i,VL0
controller:
  type: potential
  # Faster than the thesis's flocking gains (0.01/0.005/0.2) so that the group keeps up with a
  # leader moving at 0.4 m/s (lag k_f s / (k_vl √(1+s)) = 2 m instead of 7 m); the damping is
  # critical for a single robot at low speed (k_f² = 4 k_vl · 0.9).
  k_vl: 0.1
  k_iv: 0.1
  # k_ob / d balances the saturated pull (1 m/s²) at d = 1 m, so a robot pushed at the wall
  # keeps about 0.6 m of clearance from its chassis.
  k_ob: 1.0
  k_f: 0.6
  rotate_obstacle_force: true
  saturation: 1.0      # m/s², norm-preserving (the default mode)
leader:
  # East along the wall's south side, 90° left at its east end, north past it. The leader's
  # path keeps 3 m from the wall; the places of the rear robots cross the wall after the turn.
  path: [[-30, -5], [23, -5], [23, 20]]
  speed: 0.4
obstacles:
  - name: wall
    box: {center: [5, 2], size: [30, 4]}   # a 30 m × 4 m block: x in [-10, 20], y in [0, 4]
output: {trajectory_every: 10, convergence_tolerance: 0.1}
