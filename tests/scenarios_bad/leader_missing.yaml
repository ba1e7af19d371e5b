# expect-error: leader_missing.yaml:2:1: leader: missing required key 'leader' at the top level
name: leader_missing
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
