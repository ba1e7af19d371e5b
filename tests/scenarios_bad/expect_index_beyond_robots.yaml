# expect-error: expect_index_beyond_robots.yaml:10:22: expect.final_offsets.4.0: 'final_offsets.4.0': an index past the end: final_offsets has 4 entries (0..3)
name: expect_index_beyond_robots
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
expect:
  final_offsets.4.0: 0
