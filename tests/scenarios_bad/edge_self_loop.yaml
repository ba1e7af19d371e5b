# expect-error: edge_self_loop.yaml:10:7: formation.edges.1: robot 2 aligned to itself (a self-loop)
name: edge_self_loop
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation:
  shape: square
  edges:
    - [0, 1]
    - [2, 2]
controller: {type: graph}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
