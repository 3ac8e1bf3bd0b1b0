# A transfer to a URDF robot (tests/data/models/three-link.urdf): the chain base -> hand, a
# start posture and a goal in its workspace (the hand at q = 0.5, 0.8, 0.3 rad).
description: three-link URDF arm, direct start and goal
model: ../tests/data/models/three-link.urdf
discretization: { intervals: 10, scheme: trapezoidal, duration: 1.0 }
costs:
  hand_jerk: { weight: 0.5 }
  joint_jerk: { weight: 0.5 }
source:
  robot:
    base_link: base
    tip_link: hand
    elbow_link: fore
    start_q: [0.3, 0.5, 0.2]
    goal: [-0.3445, 0.2457, -0.3159]
transfer: { rate: 100, kp: 20 }
