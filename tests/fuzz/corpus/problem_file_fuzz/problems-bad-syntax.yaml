model: planar-2link
task:
  start: { q: [0.3, 1.9 }
costs: [hand_jerk]
