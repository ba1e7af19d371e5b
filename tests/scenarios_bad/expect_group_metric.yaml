# expect-error: expect_group_metric.yaml:10:20: expect.formation_error: 'formation_error' is a group of metrics, not one number: name one of them (formation_error.final, formation_error.max, formation_error.max_time, formation_error.rms)
name: expect_group_metric
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
expect:
  formation_error: {max: 0.1}
