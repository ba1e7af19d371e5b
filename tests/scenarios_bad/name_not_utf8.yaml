# expect-error: name_not_utf8.yaml:11:11: expected text in UTF-8, found bytes that are not UTF-8 in 'caf\xE9'
name: name_not_utf8
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles:
  - circle: {center: [20, 0], radius: 1}
    name: "café"
