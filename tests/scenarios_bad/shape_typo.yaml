# expect-error: shape_typo.yaml:7:10: formation.shape: expected one of diamond, line, triangle, circle, v, square, grid, offsets, found string 'sqare'; did you mean 'square'?
name: shape_typo
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation:
  shape: sqare
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
