# expect-error: handle_length_too_long.yaml:5:18: robot.handle_length: expected a number in (0, 4) (0 < L < 10 × chassis radius), found 4.5
name: handle_length_too_long
robot:
  radius: 0.4
  handle_length: 4.5
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
