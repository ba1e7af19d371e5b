# expect-error: not_a_map.yaml:2:1: expected a map of scenario keys (name, robots, formation, ...), found a list of 2
- name: not_a_map
- robots: 4
