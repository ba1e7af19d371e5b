# expect-error: count_above_limit.yaml:4:10: robots.count: expected an integer in 1..100000, found 100001
name: count_above_limit
robots:
  count: 100001
  start: {random: {region: [[0, 0], [1000, 1000]]}}
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
