# expect-error: shape_cannot_hold_count.yaml:7:10: formation.shape: shape diamond cannot hold robots.count = 5
name: shape_cannot_hold_count
robots:
  count: 5
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0], [6, 0, 0]]
formation:
  shape: diamond
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
