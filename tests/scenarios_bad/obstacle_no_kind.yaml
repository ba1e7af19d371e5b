# expect-error: obstacle_no_kind.yaml:10:5: obstacles.0: expected an obstacle with one of box, circle, polygon, wall, found a map
name: obstacle_no_kind
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles:
  - name: pillar
