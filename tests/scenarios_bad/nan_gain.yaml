# expect-error: nan_gain.yaml:9:8: controller.k_f: expected a finite number >= 0, found .nan
name: nan_gain
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller:
  type: potential
  k_f: .nan
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
