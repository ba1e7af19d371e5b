# expect-error: seed_above_uint64.yaml:3:7: seed: expected an integer in 0..18446744073709551615, found 18446744073709551616
name: seed_above_uint64
seed: 18446744073709551616
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
