# expect-error: negative_mass.yaml:4:9: robot.mass: expected a finite number > 0, found -1
name: negative_mass
robot:
  mass: -1
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
