# B2-forward (docs/benchmarks.md): the human arm with mixed weights of the paper's terms. Weights are
# shares of the cost at the task's reference motion (reference: auto, docs/dsl.md).
#
#   invoc solve examples/reach-mixed.yaml
description: B2-forward, human-arm reach with mixed cost weights
model: human-arm
discretization:
  intervals: 40
  scheme: trapezoidal
  duration: 1.1
task:
  start: { q: [0.1, 0.1, 0.3, 1.6, 0.0] }
  goal:  { hand: [0.42, -0.05, -0.08] }
costs:
  hand_jerk:     { weight: 0.25 }
  joint_jerk:    { weight: 0.45 }
  torque_change: { weight: 0.30 }
solver:
  ipopt: { tol: 1.0e-8 }
