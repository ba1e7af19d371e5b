# expect-error: controller_type_missing.yaml:8:3: controller.type: missing required key 'type' in controller
name: controller_type_missing
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller:
  k_vl: 0.01
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
