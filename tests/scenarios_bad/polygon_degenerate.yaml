# expect-error: polygon_degenerate.yaml:10:23: obstacles.0.polygon.points: the polygon is degenerate (its points lie on one line): expected a solid convex polygon
name: polygon_degenerate
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles:
  - polygon: {points: [[10, 10], [11, 11], [12, 12]]}
