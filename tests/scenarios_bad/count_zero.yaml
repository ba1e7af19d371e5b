# expect-error: count_zero.yaml:4:10: robots.count: expected an integer in 1..100000, found 0
name: count_zero
robots:
  count: 0
  start: []
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
