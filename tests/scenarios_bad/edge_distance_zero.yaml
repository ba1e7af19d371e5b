# expect-error: edge_distance_zero.yaml:8:31: formation.edges.1.2: expected a number in (0, 282842.7125], found 0
name: edge_distance_zero
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation:
  shape: square
  edges: [[0, 1, 2.0], [1, 2, 0]]
controller: {type: graph}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
