# expect-error: leader_path_empty.yaml:9:9: leader.path: expected a list of at least 1 waypoint [x, y], found an empty list
name: leader_path_empty
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader:
  path: []
  speed: 1
