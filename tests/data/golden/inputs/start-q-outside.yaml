# Transfer to the iCub right arm (docs/transfer.md): a reach with the cost weights given in the
# file (an identify result would give them through `weights: path/to/result.json`), from the
# iCub's default start posture (shoulder pitch -30, roll 30, yaw 0, elbow 45 deg; hand at
# (-0.298, 0.211, 0.029) m in the root frame: x backward, y right, z up) to a goal in front of
# the chest, up and to the left. The duration starts at the human 1.0 s and grows until the
# 50 deg/s joint velocity limits hold on the 100 Hz output.
#
#   invoc transfer examples/transfer-icub.yaml
description: iCub right arm, hand and joint jerk, direct start and goal
model: icub-arm
discretization:
  intervals: 40
  scheme: trapezoidal
  duration: 1.0                 # s: the human duration, the search's start
costs:
  hand_jerk:  { weight: 0.7 }
  joint_jerk: { weight: 0.3 }
regularization: 1.0e-4
source:
  icub:
    start_q: [1.5, 0.5236, 0.0, 0.7854]   # rad: -30, 30, 0, 45 deg
    goal: [-0.30, 0.10, 0.12]                 # m, iCub root frame
transfer:
  rate: 100                     # Hz
  kp: 20                        # 1/s
  velocity_margin: 0.01
solver:
  ipopt: { tol: 1.0e-8 }
