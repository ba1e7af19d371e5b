# expect-error: start_overlaps_robot.yaml:9:7: robots.start.3: robot 3 starts overlapping robot 0: their axles are 0.5385164807 m apart, the chassis need 0.8 m
name: start_overlaps_robot
robots:
  count: 4
  start:
    - [0, 0, 0]
    - [0, 3, 0]
    - [3, 0, 0]
    - [0.5, 0.2, 0]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
