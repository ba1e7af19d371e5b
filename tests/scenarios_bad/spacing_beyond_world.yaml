# expect-error: spacing_beyond_world.yaml:6:37: formation.spacing: the square formation's offsets reach 5e+299 m from the leader, beyond the world's limit of 100000 m: choose a smaller spacing or radius
name: spacing_beyond_world
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 1e300}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
