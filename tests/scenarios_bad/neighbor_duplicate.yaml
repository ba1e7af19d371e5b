# expect-error: neighbor_duplicate.yaml:8:22: formation.neighbors.0.2: robot 0 lists robot 1 twice
name: neighbor_duplicate
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation:
  shape: square
  neighbors: [[1, 3, 1], [2], [3], [0]]
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
