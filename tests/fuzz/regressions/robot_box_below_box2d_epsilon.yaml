# Loaded fine before the fix, then aborted the run in Box2D (b2PolygonShape::ComputeMass:
# area > b2_epsilon assertion): a 1e-25 m square chassis. Now a ScenarioError.
name: box_below_epsilon
robot: {chassis: box, box_size: [1e-25, 1e-25], handle_length: 1e-26}
robots:
  count: 2
  start: [[-5, 0, 0], [-5, 3, 0]]
formation: {shape: line, spacing: 3.0}
controller: {type: potential}
leader: {position: [0, 0]}
