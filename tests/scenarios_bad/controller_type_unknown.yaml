# expect-error: controller_type_unknown.yaml:8:9: controller.type: expected one of potential, graph, consensus, behavior, leader_follower, found string 'potentail'; did you mean 'potential'?
name: controller_type_unknown
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller:
  type: potentail
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
