# expect-error: sensor_noise_negative.yaml:4:19: robot.sensor.noise: expected a finite number >= 0, found -0.1
name: sensor_noise_negative
robot:
  sensor: {noise: -0.1}
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
