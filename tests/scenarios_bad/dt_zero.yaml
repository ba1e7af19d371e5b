# expect-error: dt_zero.yaml:4:7: sim.dt: expected a number in (0, 1], found 0
name: dt_zero
sim:
  dt: 0
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
