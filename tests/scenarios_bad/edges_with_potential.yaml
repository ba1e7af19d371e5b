# expect-error: edges_with_potential.yaml:8:10: formation.edges: 'edges' is not used by controller type potential (it aligns to J_i = neighbors)
name: edges_with_potential
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation:
  shape: square
  edges: [[0, 1]]
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
