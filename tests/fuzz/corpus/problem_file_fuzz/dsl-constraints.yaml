model: planar-2link
discretization: {intervals: 4, duration: 1.0}
task: {start: {q: [0.3, 1.9]}, goal: {q: [0.9, 1.2]}}
costs:
  joint_jerk: {}
bounds:
  expressions:
    - {expression: "sqnorm(cross(hand.pos, [0, 0, 1]))", lower: 0.01}
    - {name: box, expression: "hand.pos[1]", lower: -1, upper: 1}
    - {expression: "hand.pos.x + hand.pos.y", equal: 0.5}
    - {expression: "hand.pos", lower: 0}
