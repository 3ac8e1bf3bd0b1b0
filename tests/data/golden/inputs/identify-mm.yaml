model: planar-2link
discretization: { intervals: 20 }
source:
  tracking: { file: mm.csv }
costs: [hand_jerk, joint_jerk]
