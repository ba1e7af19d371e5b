# expect-error: leader_missing_speed.yaml:9:3: leader.speed: missing required key 'speed' in leader
name: leader_missing_speed
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader:
  path: [[0, 0], [10, 0]]
