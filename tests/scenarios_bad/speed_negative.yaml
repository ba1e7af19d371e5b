# expect-error: speed_negative.yaml:10:10: leader.speed: expected a finite number >= 0, found -0.5
name: speed_negative
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader:
  path: [[0, 0], [10, 0]]
  speed: -0.5
