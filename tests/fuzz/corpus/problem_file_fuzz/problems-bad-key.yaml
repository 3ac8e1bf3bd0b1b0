model: planar-2link
discretization: { intervals: 10, duration: 1.0 }
task:
  start: { q: [0.3, 1.9] }
  goal:  { q: [0.9, 1.2] }
costs:
  hand_jerk: { wieght: 1.0 }
