# expect-error: output_size_odd.yaml:10:10: output.size.0: expected an even integer in 64..7680, found 641
name: output_size_odd
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
output:
  size: [641, 360]
