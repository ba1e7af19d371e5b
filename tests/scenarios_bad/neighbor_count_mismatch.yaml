# expect-error: neighbor_count_mismatch.yaml:8:14: formation.neighbors: expected a list of 4 neighbour lists (one per robot, robots.count), or one of shape, rigid, none, found a list of 3
name: neighbor_count_mismatch
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation:
  shape: square
  neighbors: [[1], [2], [3]]
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
