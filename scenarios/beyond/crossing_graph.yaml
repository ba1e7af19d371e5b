# Beyond the thesis (issue 8): non-neighbours collide under the formation-graph controller
# (eq. 4.9), and the dynamic neighbourhood (controller.avoid_robots) prevents it. Twelve
# robots start at random in a square smaller than the circle they must form, so forming means
# spreading out through each other; each feels only the robots it has an edge to.
# tests/beyond checks both over seeds.
name: crossing_graph
seed: 1
# 50 Hz; the bounded law (‖u‖ ≤ ū) moves robots a few cm a step.
sim: {dt: 0.02, duration: 120}   # long enough to form; contacts (off) go on while it settles
robot: {radius: 0.4, mass: 1.0, handle_length: 0.2}
robots:
  count: 12
  start: {random: {region: [[-5, -5], [5, 5]], min_separation: 1.2}}
formation:
  shape: circle
  radius: 5.0          # chord 2.6 m between ring neighbours
  # The ring alone is not rigid; 'rigid' adds the shortest pairs until the rank is 2n − 3.
  neighbors: rigid
controller:
  type: graph
  u_max: 1.0           # ū [m/s²]
  # λ1 = 0.4: with λ1 ≥ λ2 the damping term ū λ2 σ(p) (σ < 1) can never balance a saturated
  # structural pull, so robots keep accelerating while forming; at λ1 = 0.4 the speed levels
  # off where σ(p) = λ1/λ2, at p = 0.89 m/s, slow enough to brake. (Measured with formsim
  # sweep, 8 seeds: λ1 = 0.8 left contacts in 3-5 of 8 runs even with avoidance on.)
  lambda1: 0.4
  # Off by default: the thesis's controller; tests/beyond turns it on. radius 2.0 m: as in
  # crossing_potential.yaml, 0.8 m more than the handle distance (1.2 m) at which two chassis
  # backing into each other touch, and below the chord (2.6 m) so formed neighbours do not
  # push. gain 3 m: k_rr (1/d − 1/R) = 1 at d = 1.2 m, the whole unit budget of the clipped
  # structural vector, so there avoidance overrides the structure.
  avoid_robots: {enabled: false, radius: 2.0, gain: 3}
leader: {position: [0, 0]}
output: {trajectory_every: 10, convergence_tolerance: 0.05}
