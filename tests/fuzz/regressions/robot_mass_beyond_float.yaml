# Loaded fine before the fix, then aborted the run in Box2D (b2Body::ResetMassData:
# m_I > 0 assertion): 1e300 kg over the chassis area overflows Box2D's float density.
# The loader now rejects it with a ScenarioError (tools/scenario/robot.cpp).
name: mass_beyond_float
robot: {mass: 1e300}
robots:
  count: 2
  start: [[-5, 0, 0], [-5, 3, 0]]
formation: {shape: line, spacing: 3.0}
controller: {type: potential}
leader: {position: [0, 0]}
