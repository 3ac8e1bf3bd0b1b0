# A human reach read from a trajectory CSV (data/human-reach.csv) and mapped onto the iCub by
# the default scale and offset, with the weights given and a controller block.
model: icub-arm
discretization: { intervals: 40, scheme: trapezoidal }
costs:
  hand_jerk: { weight: 0.5 }
  joint_jerk: { weight: 0.5 }
source:
  icub:
    start_q: [-0.5236, 0.5236, 0.0, 0.7854]
    human: { file: ../data/human-reach.csv }
transfer: { rate: 100, kp: 20, settle: 0.5, joint_margin: 2, velocity_margin: 0.1 }
