# expect-error: expect_min_above_max.yaml:10:42: expect.formation_error.final.max: expected max >= min, found min 0.5 > max 0.1
name: expect_min_above_max
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
expect:
  formation_error.final: {min: 0.5, max: 0.1}
