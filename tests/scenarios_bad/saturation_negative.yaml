# expect-error: saturation_negative.yaml:9:15: controller.saturation: expected a number > 0 or .inf or none, found -1
name: saturation_negative
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller:
  type: potential
  saturation: -1
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
