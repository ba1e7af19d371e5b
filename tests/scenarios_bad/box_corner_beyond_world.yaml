# expect-error: box_corner_beyond_world.yaml:10:10: obstacles.0.box: expected the box's corners within ±100000 m, found a corner at (100006.0711, -4.440892099e-16)
name: box_corner_beyond_world
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles:
  - box: {center: [99999, 0], size: [10, 10], angle_deg: 45}
