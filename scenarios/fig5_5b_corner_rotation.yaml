# Thesis Fig. 5.5 (b): the leader turns a sharp 90° corner around an obstacle; with the
# obstacle force rotated toward the leader (eq. 3.10-3.14) every vehicle follows in formation.
# Fig. 5.5 (a) is the same run with the rotation off (fig5_5a_corner_no_rotation.yaml).
name: fig5_5b_corner_rotation
# No seed: the starts are explicit and the sensors exact, so nothing is random (a seed would be warned about).
# 50 Hz resolves the fastest motion here (sliding along the wall at ~1-2 m/s moves 2-4 cm a
# step, far below the 3 m sensing range); 300 s = the 78 m path at 0.4 m/s plus 100 s to settle.
sim: {dt: 0.02, duration: 300}
robot:
  radius: 0.4
  mass: 1.0
  handle_length: 0.2
  # 24 rays 15° apart: at the 3 m range neighbouring rays are 0.8 m apart, about one chassis
  # diameter, so no wall corner slips between two rays unseen.
  sensor: {rays: 24, range: 3.0}
robots:
  count: 6
  # Already in formation around the leader's first point, heading along the path.
  start: [[-25.9, -5, 0], [-28.5, -3.5, 0], [-28.5, -6.5, 0], [-31.5, -3.5, 0], [-31.5, -6.5, 0], [-34.1, -5, 0]]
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
expect:
  collisions.robot_obstacle: 0
  collisions.robot_robot: 0
  formation_error.final: {max: 0.1}      # all follow and the diamond re-forms
  formation_error.max: {max: 4.0}
