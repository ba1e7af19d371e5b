# expect-error: yaml_tag_float_on_string.yaml:3:7: YAML tags are not accepted, found '!!int': write the value without a tag (quote it to make it a string)
name: yaml_tag_float_on_string
seed: !!int "7"
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
