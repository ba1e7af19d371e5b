# expect-error: rigid_neighbors_too_many.yaml:9:14: formation.neighbors: a rigid neighbour graph is made for at most 150 robots, found 151 (each pair is tested against the rows kept so far: O(n^3)): give neighbour lists, or edges with the graph law
name: rigid_neighbors_too_many
robots:
  count: 151
  start:
    random: {region: [[-100, -100], [100, 100]], min_separation: 2.0}
formation:
  shape: grid
  neighbors: rigid
controller: {type: graph, u_max: 0.8}
leader: {position: [0, 0]}
