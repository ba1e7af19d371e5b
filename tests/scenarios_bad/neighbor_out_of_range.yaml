# expect-error: neighbor_out_of_range.yaml:8:31: formation.neighbors.3.0: expected an integer in 0..3, found 4
name: neighbor_out_of_range
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation:
  shape: square
  neighbors: [[1], [2], [3], [4]]
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
