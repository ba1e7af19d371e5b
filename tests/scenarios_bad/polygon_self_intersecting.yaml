# expect-error: polygon_self_intersecting.yaml:11:15: obstacles.0.polygon.points: the polygon is self-intersecting: expected a convex polygon, vertices in order around it
name: polygon_self_intersecting
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles:
  - polygon:
      points: [[10, 10], [12, 12], [12, 10], [10, 12]]
