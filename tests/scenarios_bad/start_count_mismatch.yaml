# expect-error: start_count_mismatch.yaml:5:10: robots.start: expected a list of 4 starts (one per robot, robots.count), found a list of 3
name: start_count_mismatch
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
