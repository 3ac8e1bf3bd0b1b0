# An identification whose candidate set holds a user-defined term (docs/dsl.md, "Expressions"):
# examples/identify-planar.yaml with joint_jerk written as the expression sqnorm(qddd) under
# its own name. The recording is the optimum of weights (0.5, 0.3, 0.2) of hand jerk, joint jerk
# and torque change (data/planar-reach.csv); the user-defined term compiles to the same function
# as joint_jerk, so the weights come back as they do there: (0.5, 0.3, 0.2) to ~1e-5.
#
#   invoc identify examples/dsl/identify-user-term.yaml
description: B1-inverse with a user-defined candidate term (joint jerk as an expression)
model: planar-2link
discretization: { intervals: 50, scheme: trapezoidal }
source:
  tracking: { file: ../../data/planar-reach.csv }
costs:
  hand_jerk:     { reference: 25.0 }
  my_joint_jerk: { expression: "sqnorm(qddd)", reference: 666.666666666666667 }
  torque_change: { reference: 11.9047619047619048 }
regularization: 0
identify:
  method: kkt
  distance: time
  initial_weights: equal
  smoothing: 0
solver:
  ipopt: { tol: 1.0e-10 }
