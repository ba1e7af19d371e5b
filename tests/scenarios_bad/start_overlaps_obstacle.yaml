# expect-error: start_overlaps_obstacle.yaml:5:44: robots.start.3: robot 3 starts overlapping obstacle 0 'pillar': its axle is 0.2 m from it, the chassis needs 0.4 m
name: start_overlaps_obstacle
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
obstacles:
  - name: pillar
    circle: {center: [3.5, 3], radius: 0.3}
