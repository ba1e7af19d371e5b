# expect-error: missing_count.yaml:4:3: robots.count: missing required key 'count' in robots
name: missing_count
robots:
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
