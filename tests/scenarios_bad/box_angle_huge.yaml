# expect-error: box_angle_huge.yaml:10:49: obstacles.0.box.angle: expected a number in [-6.283185307, 6.283185307], found 3e38
name: box_angle_huge
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles:
  - box: {center: [20, 0], size: [1, 1], angle: 3e38}
