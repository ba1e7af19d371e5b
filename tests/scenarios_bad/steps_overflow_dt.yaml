# expect-error: steps_overflow_dt.yaml:3:29: sim.duration: expected at most 1000000000 steps (duration / dt), found duration 10 s / dt 1e-300 s = 1e+301 steps
name: steps_overflow_dt
sim: {dt: 1e-300, duration: 10}
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
