# expect-error: wrong_type_string_for_number.yaml:9:9: controller.k_ob: expected a finite number >= 0, found string 'strong'
name: wrong_type_string_for_number
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller:
  type: potential
  k_ob: strong
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
