model: planar-2link
discretization: {intervals: 4, duration: 1.0}
task: {start: {q: [0.3, 1.9]}, goal: {q: [0.9, 1.2]}}
costs:
  mine: {expression: "sqnorm(hand.vel) + qd.elbow^2 + sqrt(atan2(hand.pos.y, t))^l1"}
bounds:
  expressions:
    - {expression: "smooth_max(hand.pos.x, q.elbow, 0.01)", lower: 0}
