# expect-error: wrong_type_map_for_list.yaml:9:9: leader.path: expected a list of at least 1 waypoint [x, y], found a map
name: wrong_type_map_for_list
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader:
  path: {x: 0, y: 0}
  speed: 0.5
