# expect-error: negative_radius.yaml:4:11: robot.radius: expected a finite number > 0, found -0.4
name: negative_radius
robot:
  radius: -0.4
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
