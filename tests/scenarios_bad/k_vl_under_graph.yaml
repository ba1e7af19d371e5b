# expect-error: k_vl_under_graph.yaml:9:9: controller.k_vl: 'k_vl' is not used by controller type graph (it is a potential-field gain)
name: k_vl_under_graph
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller:
  type: graph
  k_vl: 0.01
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
