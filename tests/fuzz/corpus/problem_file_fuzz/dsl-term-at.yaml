model: planar-2link
discretization: {intervals: 4, duration: 1.0, scheme: hermite-simpson}
task: {start: {q: [0.3, 1.9]}, goal: {q: [0.9, 1.2]}}
costs:
  joint_jerk: {}
  near: {expression: "sqnorm(hand.pos - [0.25, 0.45, 0])", at: 0.4, reference: 1.0e-4}
  late: {expression: "1 / q.elbow", at: 1}
