# expect-error: min_separation_below_chassis.yaml:8:23: robots.start.random.min_separation: expected a finite number >= 0.8 (twice the chassis radius [m], so that chassis do not overlap), found 0.5
name: min_separation_below_chassis
robots:
  count: 4
  start:
    random:
      region: [[0, 0], [10, 10]]
      min_separation: 0.5
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
