# expect-error: angle_and_angle_deg.yaml:9:14: formation.angle_deg: give 'angle' or 'angle_deg', not both
name: angle_and_angle_deg
robots:
  count: 3
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0]]
formation:
  shape: v
  angle: 0.5
  angle_deg: 30
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
