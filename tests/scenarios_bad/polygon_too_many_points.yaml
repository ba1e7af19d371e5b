# expect-error: polygon_too_many_points.yaml:10:23: obstacles.0.polygon.points: expected a list of 3 to 8 points [x, y] (a convex polygon), found a list of 9
name: polygon_too_many_points
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles:
  - polygon: {points: [[10, 0], [9, 4], [7, 7], [4, 9], [0, 10], [-4, 9], [-7, 7], [-9, 4], [-10, 0]]}
