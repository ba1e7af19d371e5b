# expect-error: polygon_non_convex.yaml:12:15: obstacles.1.polygon.points: the polygon is not convex: expected a convex polygon (split a concave one into convex parts)
name: polygon_non_convex
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles:
  - box: {center: [20, 20], size: [1, 1]}
  - polygon:
      points: [[10, 10], [14, 10], [12, 11], [14, 12], [10, 12]]
