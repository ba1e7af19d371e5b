# expect-error: edge_duplicate.yaml:8:27: formation.edges.2: duplicate edge [0, 1] (first as edge 0)
name: edge_duplicate
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation:
  shape: square
  edges: [[0, 1], [1, 2], [0, 1, 2.0]]
controller: {type: graph}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
