# expect-error: u_max_under_potential.yaml:9:10: controller.u_max: 'u_max' is not used by controller type potential (it is a graph-controller gain)
name: u_max_under_potential
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller:
  type: potential
  u_max: 1.0
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
