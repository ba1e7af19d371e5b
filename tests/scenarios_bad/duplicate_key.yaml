# expect-error: duplicate_key.yaml:10:3: controller.k_ob: duplicate key 'k_ob'
name: duplicate_key
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller:
  type: potential
  k_ob: 1
  k_ob: 2
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
