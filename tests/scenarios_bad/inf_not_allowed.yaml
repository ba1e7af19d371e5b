# expect-error: inf_not_allowed.yaml:4:13: sim.duration: expected a finite number > 0, found .inf
name: inf_not_allowed
sim:
  duration: .inf
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
