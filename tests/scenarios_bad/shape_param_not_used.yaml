# expect-error: shape_param_not_used.yaml:8:11: formation.radius: 'radius' is not used by shape square (used by: circle)
name: shape_param_not_used
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation:
  shape: square
  radius: 3
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
