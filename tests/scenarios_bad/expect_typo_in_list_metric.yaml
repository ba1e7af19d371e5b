# expect-error: expect_typo_in_list_metric.yaml:10:21: expect.final_offset.2.1: no metric 'final_offset.2.1' in metrics.json; did you mean 'final_offsets.2.1'?
name: expect_typo_in_list_metric
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
expect:
  final_offset.2.1: {min: -1}
