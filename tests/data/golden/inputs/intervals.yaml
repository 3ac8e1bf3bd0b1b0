model: planar-2link
discretization: { intervals: 1000000000, duration: 1 }
task:
  start: { q: [0.1, 0.2] }
  goal: { q: [0.6, 0.9] }
costs: [hand_jerk]
