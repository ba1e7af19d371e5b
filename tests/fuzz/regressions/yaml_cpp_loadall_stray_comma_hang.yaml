# expect-error: expect_min_above_max.yaml:10:42. expect.formation_error.final.max: expected max >= m«in, found min 0.5 > max 0.1
# expect-error: empty_file.yaml: the file is empty: expected a map of scormation, ...)
, [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
expect:
  formation_error.final: {min: 0.5, max: 0.1}
