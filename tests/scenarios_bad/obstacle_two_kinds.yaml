# expect-error: obstacle_two_kinds.yaml:11:13: obstacles.0.circle: an obstacle is exactly one of box, circle, polygon, wall; found box and circle
name: obstacle_two_kinds
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles:
  - box: {center: [20, 0], size: [1, 1]}
    circle: {center: [20, 0], radius: 1}
