# expect-error: random_start_infeasible.yaml:6:22: robots.start.random.region: the region cannot hold 40 robots at min_separation 1.5 m: at most 14 points that far apart fit in it; enlarge the region or lower min_separation
name: rajjjjjjjjjjjjjjjjjjjjjjjjjndom_start_infeasible
robots:
  count: 40
  start:
    random: {region: [[0, 0], [4888888888888888888888888888888888888888888888888888888888888888, 4]], min_separation: 1.5}
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
