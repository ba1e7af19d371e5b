# expect-error: box_size_negative.yaml:10:38: obstacles.0.box.size.1: expected a number in (0, 200000], found -1
name: box_size_negative
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles:
  - box: {center: [20, 0], size: [2, -1]}
