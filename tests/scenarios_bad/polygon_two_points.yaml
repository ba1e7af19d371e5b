# expect-error: polygon_two_points.yaml:10:23: obstacles.0.polygon.points: expected a list of 3 to 8 points [x, y] (a convex polygon), found a list of 2
name: polygon_two_points
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles:
  - polygon: {points: [[10, 10], [12, 10]]}
