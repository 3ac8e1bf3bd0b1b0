# The iCub right arm (v1) reaching upwards: shoulder pitch, roll, yaw and elbow move, torso and
# wrist stay at 0. Joint ranges and the 50 deg/s velocity limit (an assumption of the model file)
# are bounds of the solve. Positions are in the iCub root frame that the DH chain starts from
# (models/data/icub-arm.yaml); `invoc model icub-arm --fk q1,q2,q3,q4` prints hand positions.
#
#   invoc solve examples/icub-reach.yaml
description: iCub arm reach, mixed hand and joint jerk
model: icub-arm
discretization:
  intervals: 40
  scheme: trapezoidal
  duration: 2.0
task:
  start: { q: [-0.52, 0.52, 0.0, 0.87] }     # shoulder pitch, roll, yaw, elbow (rad)
  goal:  { hand: [-0.2845, 0.1436, 0.2674] }  # m, iCub root frame
costs:
  hand_jerk: { weight: 0.6 }
  joint_jerk: { weight: 0.4 }
solver:
  ipopt: { tol: 1.0e-8 }
