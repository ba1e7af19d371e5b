# expect-error: expect_index_huge.yaml:10:41: expect.final_offsets.18446744073709551616.0: expected list indices in 0..999999999 in the metric name, found '18446744073709551616' in 'final_offsets.18446744073709551616.0'
name: expect_index_huge
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
expect:
  final_offsets.18446744073709551616.0: 0
