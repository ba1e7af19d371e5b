# expect-error: expect_unknown_metric.yaml:10:25: expect.formation_eror.final: no metric 'formation_eror.final' in metrics.json; did you mean 'formation_error.final'?
name: expect_unknown_metric
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
expect:
  formation_eror.final: {max: 0.1}
