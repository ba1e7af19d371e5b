# expect-error: key_with_escape_sequence.yaml:3:5: a control character is not allowed in YAML text, found U+001B (write it as "\x1B" in a double-quoted string)
name: key_with_escape_sequence
"col[31mor": 1
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
