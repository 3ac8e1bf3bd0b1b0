model: planar-2link
discretization: { intervals: 20 }
source:
  tracking: { file: ms.csv }
costs: [hand_jerk, joint_jerk]
