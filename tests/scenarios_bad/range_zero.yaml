# expect-error: range_zero.yaml:5:12: robot.sensor.range: expected a finite number > 0, found 0
name: range_zero
robot:
  sensor:
    range: 0
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
