# A cost term evaluated at a time (docs/dsl.md, "Terms at a time"): B1's planar reach (examples/
# planar-reach.yaml) whose goal fixes only the elbow's position (the shoulder at 0.9 rad), so the
# final elbow angle — and with it the hand — is free. The term `land` is the hand's squared
# distance to (0.02105, 0.53632) m, the hand of the posture (0.9, 1.2), evaluated at the final
# time only (`at: 1`, the last node) instead of integrated; with reference 1e-8 m^2 it brings
# the hand there (to ~1e-8 m; the solve without it ends 7.8 cm away).
#
#   invoc solve examples/dsl/final-hand-target.yaml
description: planar reach, elbow position goal, a cost on the final hand position
model: planar-2link
discretization: { intervals: 20, duration: 1.0 }
task:
  start: { q: [0.3, 1.9] }
  goal:  { position: [0.19269909016390596, 0.24283134198451986, 0], point: elbow }
costs:
  hand_jerk:     { weight: 0.6, reference: 25.0 }
  joint_jerk:    { weight: 0.3, reference: 666.666666666666667 }
  torque_change: { weight: 0.1, reference: 11.9047619047619048 }
  land:
    expression: "sqnorm(hand.pos - [0.021051414599954438, 0.53632252664513702, 0])"
    at: 1
    weight: 1
    reference: 1.0e-8
regularization: 0
bounds:
  joints: false
  velocities: false
solver:
  ipopt: { tol: 1.0e-10 }
