# expect-error: typo_key.yaml:9:3: controller.k_VL: unknown key 'k_VL' in controller; did you mean 'k_vl'?
name: typo_key
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller:
  type: potential
  k_VL: 0.1
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
