# expect-error: expect_text_metric.yaml:10:11: expect.status: 'status' is text in metrics.json; expect: compares numbers (and booleans as 1 or 0)
name: expect_text_metric
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
expect:
  status: 1
