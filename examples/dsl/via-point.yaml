# A via-point reach (docs/dsl.md, "Via-points and windows"): B1's planar reach (examples/
# planar-reach.yaml) that must pass through the point (0.25, 0.45) m at 40 % of the motion. The
# free motion's hand is about 5 cm from it then. `at` is a fraction of the duration, snapped to
# the nearest node: with N = 20, 0.4 is node 8 exactly (t = 0.4 s). The planar arm's hand has
# z = 0 always, so the via-point names the two components it constrains.
#
#   invoc solve examples/dsl/via-point.yaml
#   invoc solve examples/dsl/via-point.yaml --warm-start results/via-point   # from the result
description: planar reach through a via-point at 40 % of the motion
model: planar-2link
discretization: { intervals: 20, duration: 1.0 }
task:
  start: { q: [0.3, 1.9] }
  goal:  { q: [0.9, 1.2] }
costs:
  hand_jerk:     { weight: 0.5, reference: 25.0 }
  joint_jerk:    { weight: 0.3, reference: 666.666666666666667 }
  torque_change: { weight: 0.2, reference: 11.9047619047619048 }
regularization: 0
bounds:
  expressions:
    - name: via
      expression: "[hand.pos.x, hand.pos.y]"
      equal: [0.25, 0.45]
      at: 0.4
solver:
  ipopt: { tol: 1.0e-10 }
