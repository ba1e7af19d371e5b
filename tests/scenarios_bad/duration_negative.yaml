# expect-error: duration_negative.yaml:3:27: sim.duration: expected a finite number > 0, found -5
name: duration_negative
sim: {dt: 0.01, duration: -5}
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
