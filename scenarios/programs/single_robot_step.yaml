# One robot, its handle 2 m behind its place, a leader at rest, no neighbours, no obstacles:
# the test case of programs/linear_damping.cpp. With k_vl = 1 1/s² and critical linear
# damping (c = 2 1/s) the error is e(t) = 2 (1 + t) e^(−t) m: 0.0809 m at t = 5 s, approached
# without overshoot. (The axle starts 2.2 m behind: the handle is L = 0.2 m ahead of it.)
name: single_robot_step
sim: {dt: 0.01, duration: 5}
robots:
  count: 1
  start: [[-2.2, 0, 0]]
formation:
  shape: offsets
  offsets: [[0, 0]]
  neighbors: [[]]
controller: {type: potential, k_vl: 1, k_iv: 0, k_ob: 0}
leader: {position: [0, 0]}
output: {convergence_tolerance: 0.1}
