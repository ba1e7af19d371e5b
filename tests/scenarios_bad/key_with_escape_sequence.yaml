# expect-error: key_with_escape_sequence.yaml:3:1: col\x1B[31mor: unknown key 'col\x1B[31mor' at the top level (allowed: name, seed, sim, robot, robots, formation, controller, leader, obstacles, output, expect)
name: key_with_escape_sequence
"col[31mor": 1
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
