# expect-error: yaml_tag_custom.yaml:9:12: YAML tags are not accepted, found '!shapes': write the value without a tag (quote it to make it a string)
name: yaml_tag_custom
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles: !shapes
  - circle: {center: [20, 0], radius: 1}
