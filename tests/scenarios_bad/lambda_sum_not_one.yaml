# expect-error: lambda_sum_not_one.yaml:10:12: controller.lambda2: expected lambda1 + lambda2 = 1 (eq. 4.9), found 0.5 + 0.6 = 1.1
name: lambda_sum_not_one
robots:
  count: 4
  start: [[0, 0, 0], [0, 3, 0], [3, 0, 0], [3, 3, 0]]
formation: {shape: square, spacing: 2}
controller:
  type: graph
  lambda1: 0.5
  lambda2: 0.6
leader: {path: [[0, 0], [10, 0]], speed: 0.5}
