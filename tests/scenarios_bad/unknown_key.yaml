# expect-error: unknown_key.yaml:5:3: sim.steps: unknown key 'steps' in sim (allowed: dt, duration, velocity_iterations, position_iterations, threads)
name: unknown_key
sim:
  dt: 0.01
  steps: 100
robots: {count: 1, start: [[0, 0, 0]]}
formation: {shape: grid}
controller: {type: potential}
leader: {position: [5, 0]}
