# expect-error: box_size_with_disk.yaml:5:13: robot.box_size: 'box_size' is not used with chassis: disk (set chassis: box)
name: box_size_with_disk
robot:
  chassis: disk
  box_size: [0.8, 0.6]
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
