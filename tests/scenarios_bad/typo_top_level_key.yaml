# expect-error: typo_top_level_key.yaml:6:1: formaton: unknown key 'formaton' at the top level; did you mean 'formation'?
name: typo_top_level_key
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formaton: {shape: square}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
