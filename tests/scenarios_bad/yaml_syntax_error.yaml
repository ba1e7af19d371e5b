# expect-error: yaml_syntax_error.yaml:9:1: YAML syntax error
name: yaml_syntax_error
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5
