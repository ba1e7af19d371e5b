# expect-error: wrong_type_float_for_integer.yaml:4:10: robots.count: expected an integer in 1..100000, found 4.0
name: wrong_type_float_for_integer
robots:
  count: 4.0
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
