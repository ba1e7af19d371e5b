# expect-error: wall_zero_length_segment.yaml:10:20: obstacles.0.wall.points: points 1 and 2 are 0 m apart: expected a segment of at least 0.005 m (no zero-length segments)
name: wall_zero_length_segment
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles:
  - wall: {points: [[-5, -5], [5, -5], [5, -5], [5, 5]]}
