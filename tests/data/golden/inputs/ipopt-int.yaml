# B1-forward (docs/benchmarks.md): planar 2-link arm, minimise 0.5 J1 + 0.3 J2 + 0.2 J3 (hand jerk,
# joint jerk, torque change) between two postures in T = 1 s. Each term has the benchmark's fixed
# scale S = (4.0e-2, 1.5e-3, 8.4e-2), written here as reference = 1/S, and no regularisation, so
# the objective is the benchmark's: 0.991258 at N = 50 (1.013419, 0.985564, 0.984112 at
# N = 25, 100, 200).
#
#   invoc solve examples/planar-reach.yaml
description: B1-forward, planar 2-link reach with the benchmark's fixed term scales
model: planar-2link
discretization:
  intervals: 50
  scheme: trapezoidal
  duration: 1.0
task:
  start: { q: [0.3, 1.9] }
  goal:  { q: [0.9, 1.2] }
costs:
  hand_jerk:     { weight: 0.5, reference: 25.0 }               # 1 / 4.0e-2
  joint_jerk:    { weight: 0.3, reference: 666.666666666666667 } # 1 / 1.5e-3
  torque_change: { weight: 0.2, reference: 11.9047619047619048 } # 1 / 8.4e-2
regularization: 0          # B1 has none: the three terms determine the motion
bounds: { joints: false, velocities: false }
solver:
  ipopt: { max_iter: 99999999999 }
