# The synthetic kitchen set's 'drawer' reach (data/synthetic-kitchen/synth.yaml) transferred to the
# iCub: human start = the hand of the set's start posture, goal as in synth.yaml (human-arm
# frame), mapped by the default scale and offset. Weights: the set's hidden ones until the
# identify step replaces them (run.sh); see docs/transfer.md.
description: kitchen drawer reach on the iCub
model: icub-arm
discretization: { intervals: 40, scheme: trapezoidal }
costs:
  hand_jerk: { weight: 0.1 }
  joint_jerk: { weight: 0.7 }
  torque_change: { weight: 0.2 }
regularization: 1.0e-4
source:
  icub:
    start_q: [-0.1, 0.5, 0.5, 1.4]          # rad: elbow flexed 80 deg, forearm forward
    human:
      start: [0.3482, -0.0651, -0.2285]   # m, hand at start_q (0.3, 0.2, 0, 1.4, 0)
      goal: [0.30, -0.20, -0.35]
      duration: 1.0
solver: { ipopt: { tol: 1.0e-8 } }
