model: human-arm
discretization: { intervals: 10 }
source:
  tracking: { file: poses.csv, format: tum-kitchen }
costs: [hand_jerk]
