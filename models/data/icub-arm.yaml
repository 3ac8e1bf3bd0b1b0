# iCub right arm (v1): the torso and arm chain of iKin, with iDyn inertias. Facts and sources:
# docs/models.md ("icub-arm").
#
# Kinematics: standard DH as in iKin (robotology/icub-main, src/libraries/iKin/src/iKinFwd.cpp,
# iCubArm, type "right", versions below 3): theta = q + offset,
#   H = Rz(theta) Tz(D) Tx(A) Rx(alpha),
# preceded by the base transform H0. The model's base frame B is the iCub root frame the DH chain
# starts from (before H0); gravity (0, 0, -9.81) m/s^2 in it.
# Active joints (as in the paper's reaching): shoulder pitch, roll, yaw and elbow. Torso and wrist
# are fixed at 0 by default (set active: true to move them).
# Limits: joint ranges from iKin (deg); torque limits (N m) from the legacy v1 URDF in
# robotology/icub-models-generator; velocity limits: assumption (see joint_velocity_limit).
name: icub-arm
description: iCub right arm v1 (iKin DH, iDyn inertias); shoulder and elbow active

parameters:
  # jntVelMax lives in each robot's own configuration and was not available: 50 deg/s per joint
  # is an assumption, a parameter of the file.
  joint_velocity_limit: 50    # deg/s

gravity: [0, 0, -9.81]

# What a transfer onto this arm assumes where the transfer file does not say (docs/transfer.md):
# the start posture of shoulder pitch, roll, yaw and elbow (the forearm in front of the body),
# and the rotation of `source: icub:` from the human-arm frame (x forward, y left, z up) to the
# iCub root frame (x backward, y right, z up).
transfer:
  start_q: [-30 * pi / 180, 30 * pi / 180, 0, 45 * pi / 180]
  human_rotation: [[-1, 0, 0],
                   [0, -1, 0],
                   [0, 0, 1]]

base:                          # H0
  rotation: [[0, -1, 0],
             [0, 0, -1],
             [1, 0, 0]]
  position: [0, 0, 0]

joints:
  - name: torso_pitch          # link 0
    dh: { a: 0.032, d: 0, alpha: pi/2, offset: 0 }
    active: false
    value: 0
    lower: -22 deg
    upper: 84 deg
    velocity: joint_velocity_limit deg
  - name: torso_roll           # link 1
    dh: { a: 0, d: -0.0055, alpha: pi/2, offset: -pi/2 }
    active: false
    value: 0
    lower: -39 deg
    upper: 39 deg
    velocity: joint_velocity_limit deg
  - name: torso_yaw            # link 2
    dh: { a: -0.0233647, d: -0.1433, alpha: pi/2, offset: -105 deg }
    active: false
    value: 0
    lower: -59 deg
    upper: 59 deg
    velocity: joint_velocity_limit deg
  - name: shoulder_pitch       # link 3
    dh: { a: 0, d: -0.10774, alpha: pi/2, offset: -pi/2 }
    lower: -95.5 deg
    upper: 5 deg
    velocity: joint_velocity_limit deg
    torque: 84
  - name: shoulder_roll        # link 4
    dh: { a: 0, d: 0, alpha: -pi/2, offset: -pi/2 }
    lower: 0 deg
    upper: 160.8 deg
    velocity: joint_velocity_limit deg
    torque: 84
  - name: shoulder_yaw         # link 5
    dh: { a: -0.015, d: -0.15228, alpha: -pi/2, offset: -105 deg }
    lower: -37 deg
    upper: 100 deg
    velocity: joint_velocity_limit deg
    torque: 34
  - name: elbow                # link 6
    dh: { a: 0.015, d: 0, alpha: pi/2, offset: 0 }
    lower: 5.5 deg
    upper: 106 deg
    velocity: joint_velocity_limit deg
    torque: 20
  - name: wrist_prosup         # link 7
    dh: { a: 0, d: -0.1373, alpha: pi/2, offset: -pi/2 }
    active: false
    value: 0
    lower: -50 deg
    upper: 50 deg
    velocity: joint_velocity_limit deg
    torque: 0.45
  - name: wrist_pitch          # link 8
    dh: { a: 0, d: 0, alpha: pi/2, offset: pi/2 }
    active: false
    value: 0
    lower: -65 deg
    upper: 10 deg
    velocity: joint_velocity_limit deg
    torque: 0.65
  - name: wrist_yaw            # link 9
    dh: { a: 0.0625, d: 0.016, alpha: 0, offset: pi }
    active: false
    value: 0
    lower: -25 deg
    upper: 25 deg
    velocity: joint_velocity_limit deg
    torque: 0.65

# Dynamics: iDyn (src/libraries/iDyn/src/iDyn.cpp, iCubArmDyn, "right"). COM in the link's DH
# frame (the frame after that link's DH transform, i.e. the joint's frame here), inertia
# [Ixx, Ixy, Ixz, Iyy, Iyz, Izz] about the COM with axes parallel to that frame, SI units.
# Links 0, 1, 2 and 8 carry no mass.
bodies:
  - name: link3
    joint: shoulder_pitch
    mass: 0.189
    com: [0.005e-3, 18.7e-3, 1.19e-3]
    inertia: [123.0e-6, 0.021e-6, -0.001e-6, 24.4e-6, 4.22e-6, 113.0e-6]
  - name: link4
    joint: shoulder_roll
    mass: 0.179
    com: [-0.094e-3, -6.27e-3, -16.6e-3]
    inertia: [137.0e-6, -0.453e-6, 0.203e-6, 83.0e-6, 20.7e-6, 99.3e-6]
  - name: link5
    joint: shoulder_yaw
    mass: 0.884
    com: [1.79e-3, -62.9e-3, 0.064e-3]
    inertia: [743.0e-6, 63.9e-6, 0.851e-6, 336.0e-6, -3.61e-6, 735.0e-6]
  - name: link6
    joint: elbow
    mass: 0.074
    com: [-13.7e-3, -3.71e-3, 1.05e-3]
    inertia: [28.4e-6, -0.502e-6, -0.399e-6, 9.24e-6, -0.371e-6, 29.9e-6]
  - name: link7
    joint: wrist_prosup
    mass: 0.525
    com: [-0.347e-3, 71.3e-3, -4.76e-3]
    inertia: [766.0e-6, 5.66e-6, 1.40e-6, 164.0e-6, 18.2e-6, 699.0e-6]
  - name: link9
    joint: wrist_yaw
    mass: 0.213
    com: [7.73e-3, -8.05e-3, -9.00e-3]
    inertia: [154.0e-6, 12.6e-6, -6.08e-6, 250.0e-6, 17.6e-6, 378.0e-6]

points:
  - name: elbow                # origin of the frame after link 5, on the elbow axis
    joint: shoulder_yaw
    position: [0, 0, 0]
  - name: hand                 # iKin's end-effector: origin of H0 H(0) ... H(9)
    joint: wrist_yaw
    position: [0, 0, 0]
