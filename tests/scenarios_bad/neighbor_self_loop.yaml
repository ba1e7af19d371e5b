# expect-error: neighbor_self_loop.yaml:8:21: formation.neighbors.1.0: robot 1 lists itself as a neighbour (a self-loop)
name: neighbor_self_loop
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation:
  shape: square
  neighbors: [[1], [1], [3], [0]]
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
