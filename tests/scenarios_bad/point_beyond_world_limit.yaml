# expect-error: point_beyond_world_limit.yaml:6:32: robots.start.random.region.1.0: expected a number in [-100000, 100000], found 4.8e63
name: point_beyond_world_limit
robots:
  count: 4
  start:
    random: {region: [[0, 0], [4.8e63, 4]], min_separation: 1.5}
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
