# expect-error: steps_overflow_duration.yaml:3:27: sim.duration: expected at most 1000000000 steps (duration / dt), found duration 1e+300 s / dt 0.01 s = 1e+302 steps
name: steps_overflow_duration
sim: {dt: 0.01, duration: 1e300}
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
