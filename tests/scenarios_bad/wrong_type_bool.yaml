# expect-error: wrong_type_bool.yaml:10:11: output.frames: expected true or false, found string 'yes'
name: wrong_type_bool
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
output:
  frames: yes
