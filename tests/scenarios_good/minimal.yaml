# Only the required keys: everything else takes its default (docs/scenario-format.md).
name: minimal
robots:
  count: 6
  start:
    - [-10, -5, 0]
    - [-10, 0, 0]
    - [-10, 5, 0]
    - [-15, -5, 0]
    - [-15, 0, 0]
    - [-15, 5, 0]
formation:
  shape: diamond
controller:
  type: potential
leader:
  position: [0, 0]
