# expect-error: circle_beyond_world.yaml:10:42: obstacles.0.circle.radius: expected the circle within ±100000 m, found it reaching 100009 m from the origin along an axis
name: circle_beyond_world
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles:
  - circle: {center: [0, 99999], radius: 10}
