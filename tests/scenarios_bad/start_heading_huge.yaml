# expect-error: start_heading_huge.yaml:5:40: robots.start.2.2: expected a number in [-1000, 1000], found 1e300
name: start_heading_huge
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 1e300], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
