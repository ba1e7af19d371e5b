# expect-error: frames_overflow_speedup.yaml:9:33: output.speedup: expected at most 10000000 frames (duration × fps / speedup + 1), found 60 s × 30 / 1e-12 + 1 = 1.8e+15 frames
name: frames_overflow_speedup
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
output: {frames: true, speedup: 1e-12}
