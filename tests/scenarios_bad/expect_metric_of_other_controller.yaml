# expect-error: expect_metric_of_other_controller.yaml:10:28: expect.max_relative_edge_error: 'max_relative_edge_error' is written only for a controller that controls edge distances (graph); this scenario's potential controller follows places
name: expect_metric_of_other_controller
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller: {type: potential}
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
expect:
  max_relative_edge_error: {max: 0.01}
