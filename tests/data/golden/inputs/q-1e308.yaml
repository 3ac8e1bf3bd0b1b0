# B2-minjerk (docs/benchmarks.md): the human arm reaching with hand jerk alone. The optimum is the
# Flash-Hogan minimum-jerk reach: a straight hand path with the closed-form time profile
# 10s^3 - 15s^4 + 6s^5 (deviation ~0.06 mm at N = 50). The hand-only cost leaves the joint null
# space and the muscle forces to the fixed regularisation (default epsilon 1e-4, docs/method.md).
#
#   invoc solve examples/reach-minjerk.yaml
description: B2-minjerk, human-arm minimum hand jerk reach
model: human-arm
discretization:
  intervals: 50
  scheme: trapezoidal
  duration: 0.9
task:
  start: { q: [1e308, 0.2, 0.0, 1.4, 0.0] }   # shoulder flexion, abduction, rotation, elbow, forearm
  goal:  { hand: [0.40, -0.16, -0.05] }     # m, shoulder frame: x forward, y left, z up
costs:
  hand_jerk: { weight: 1.0 }
solver:
  ipopt: { tol: 1.0e-8 }
