# expect-error: rays_zero.yaml:4:18: robot.sensor.rays: expected an integer in 1..1024, found 0
name: rays_zero
robot:
  sensor: {rays: 0, range: 3}
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
