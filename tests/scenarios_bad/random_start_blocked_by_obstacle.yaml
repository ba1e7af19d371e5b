# expect-error: random_start_blocked_by_obstacle.yaml:6:22: robots.start.random.region: the region cannot hold 4 robots at min_separation 1.2 m clear of the obstacles: robot 0 found no free place in 1000 random tries; enlarge the region or lower min_separation
name: random_start_blocked_by_obstacle
robots:
  count: 4
  start:
    random: {region: [[0, 0], [4, 4]]}
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles:
  - box: {center: [2, 2], size: [5, 5]}
