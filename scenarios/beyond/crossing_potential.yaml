# Beyond the thesis (issue 8): non-neighbours collide under the thesis's controller.
# Twelve robots start at random inside a 12 m × 12 m square and must form a circle of radius
# 5 m around a fixed leader at the square's centre: to reach its place on the far side a robot
# has to cross the group, and it only feels its two ring neighbours (eq. 3.4-3.7), so it runs
# into the others. With the dynamic neighbourhood (controller.avoid_robots) every robot within
# `radius` repels, and the circle forms without a contact. tests/beyond checks both over seeds.
name: crossing_potential
seed: 1
# 50 Hz; 90 s: the circle forms in about 40-50 s with these gains, the rest shows it stays formed.
sim: {dt: 0.02, duration: 90}
robot: {radius: 0.4, mass: 1.0, handle_length: 0.2}
robots:
  count: 12
  # Random starts in the square the circle encloses; 1.2 m apart (0.4 m gap between chassis).
  start: {random: {region: [[-6, -6], [6, 6]], min_separation: 1.2}}
formation:
  shape: circle
  radius: 5.0          # chord 2.6 m between neighbours
controller:
  type: potential
  # Faster than the thesis's flocking gains (0.01/0.005/0.2) so that 90 s is enough.
  k_vl: 0.1
  k_iv: 0.05
  # Overdamped (k_f² = 1.44 > 4 k_vl): the top speed, where k_f v / √(1+v) meets the
  # saturation, is 2.1 m/s, and the robots do not overshoot into each other while forming.
  k_f: 1.2
  # m/s², norm-preserving. The repulsion is inside the saturated sum, so the saturation is
  # also the hardest a robot can brake: 2 m/s² stops it from 2 m/s in 1 m. (Measured with
  # formsim sweep, 10 seeds: saturation 1.0 with radius 2.0 left 3 of 10 runs with a contact.)
  saturation: 2.0
  # Off by default: the thesis's controller; tests/beyond turns it on. radius 2.0 m: handles
  # sit 0.2 m ahead of the axles, so two chassis backing into each other touch with handles
  # up to 1.2 m apart; 2.0 m leaves 0.8 m to brake, and stays below the circle's chord
  # (2.6 m), so formed neighbours do not push each other and the circle forms exactly.
  # gain 20 m²/s²: k_rr (1/d − 1/R) = 6.7 m/s² at d = 1.2 m, past the saturation, so the
  # repulsion wins there over any pull (gains 5 and 10 left contacts in 2 of 8 runs).
  avoid_robots: {enabled: false, radius: 2.0, gain: 20}
leader: {position: [0, 0]}
output: {trajectory_every: 10, convergence_tolerance: 0.1}
