# An identify file: a list of candidate terms, a tracking source, the method.
model: planar-2link
discretization: { intervals: 20, scheme: euler }
source:
  tracking: { file: recorded.csv }
costs: [hand_jerk, joint_jerk, torque_change, planar_hand_jerk]
identify:
  method: nested-gradient
  distance: time
