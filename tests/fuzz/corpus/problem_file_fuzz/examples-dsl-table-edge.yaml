# A reach over a table edge (docs/dsl.md, "Expressions"): B1's planar reach (examples/
# planar-reach.yaml) in a vertical plane, y up. The hand starts beside a table, right of its edge
# at x = 0.06 m and below its top at y = 0.50 m, and ends on it; the straight-ish minimum-cost
# path would cut 15 mm deep through the table's corner (at x = 0.06 m it is at y = 0.49 m). The
# hand must stay out of the table, right of the edge or above the top:
#
#     max(hand.pos.x - 0.06, hand.pos.y - 0.50) >= 0,
#
# written with smooth_max (eps = 2 mm, so the corner is rounded by at most eps/2 = 1 mm) because
# the solver needs derivatives. The solved path goes up first, then over the edge.
#
#   invoc solve examples/dsl/table-edge.yaml
description: planar reach over a table edge (a user-defined path constraint)
model: planar-2link
discretization: { intervals: 30, duration: 1.0 }
task:
  start: { q: [0.3, 1.9] }
  goal:  { q: [0.9, 1.2] }
costs:
  hand_jerk:     { weight: 0.5, reference: 25.0 }
  joint_jerk:    { weight: 0.3, reference: 666.666666666666667 }
  torque_change: { weight: 0.2, reference: 11.9047619047619048 }
regularization: 0
bounds:
  joints: false
  velocities: false
  expressions:
    - name: out of the table
      expression: "smooth_max(hand.pos.x - 0.06, hand.pos.y - 0.50, 0.002)"
      lower: 0
solver:
  ipopt: { tol: 1.0e-8 }
