# Human right arm: 5 DOF (shoulder 3, elbow 1, forearm pronation 1), 7 lumped muscle pairs.
# Facts and sources: docs/models.md ("human-arm"). Structure from the seed paper (Albrecht,
# Leibold, Ulbrich et al., Humanoids 2011); its parameter values (NACO 2012) were not available, so
# the numbers below are invoc's, each marked with its source or the word assumption.
#
# Frames (docs/models.md, "Conventions"): SI units, base frame at the shoulder joint centre,
# x forward, y left, z up. Zero pose: arm hanging along -z, elbow extended, forearm neutral. Each
# joint turns about its axis expressed in the frame left by the joints before it.
#
# Every number may be an expression over `parameters` (override them from a problem file, e.g.
# parameters: { body_mass: 80, upper_arm_length: 0.30 }).
name: human-arm
description: human right arm, 5 DOF, 7 lumped muscle pairs (de Leva 1996 segment inertia)

parameters:
  body_mass: 75               # kg; assumption, a parameter of the file
  upper_arm_length: 0.282     # L1 (m), de Leva (1996) male mean (not checked here)
  forearm_length: 0.269       # L2 (m), de Leva (1996) male mean (not checked here)
  hand_length: 0.086          # m beyond the wrist, de Leva (1996)

gravity: [0, 0, -9.81]        # m/s^2 along -z

# Joint ranges: assumption, rounded from common clinical range-of-motion tables.
joints:
  - name: shoulder_flexion        # positive: arm swings forward
    axis: [0, -1, 0]
    lower: -60 deg
    upper: 180 deg
  - name: shoulder_abduction      # positive: arm swings out to the right
    axis: [-1, 0, 0]
    lower: -30 deg
    upper: 180 deg
  - name: shoulder_rotation       # internal rotation positive, about the upper arm
    axis: [0, 0, 1]
    lower: -90 deg
    upper: 90 deg
  - name: elbow_flexion
    axis: [0, -1, 0]
    origin: [0, 0, -upper_arm_length]   # elbow centre
    lower: 0 deg
    upper: 150 deg
  - name: forearm_pronation       # about the forearm, at the elbow centre
    axis: [0, 0, -1]
    lower: -90 deg
    upper: 90 deg

# Segment inertia: de Leva (1996) Table 4, male (checked in pyomeca/biobuddy,
# biobuddy/characteristics/de_leva.py): mass fraction of body_mass, COM from the proximal end as a
# fraction of the length, radii of gyration r as fractions of the length; I = m (r L)^2 about the
# COM. Axis mapping (assumption): sagittal radius -> x, transverse -> y, longitudinal -> z (the
# segment's long axis), with axes parallel to the joint frame, products of inertia 0.
bodies:
  - name: upper_arm
    joint: shoulder_rotation
    mass: 0.0271 * body_mass
    com: [0, 0, -0.5772 * upper_arm_length]
    inertia: [0.0271 * body_mass * (0.285 * upper_arm_length)^2,
              0.0271 * body_mass * (0.269 * upper_arm_length)^2,
              0.0271 * body_mass * (0.158 * upper_arm_length)^2]
  - name: forearm
    joint: forearm_pronation
    mass: 0.0162 * body_mass
    com: [0, 0, -0.4574 * forearm_length]
    inertia: [0.0162 * body_mass * (0.276 * forearm_length)^2,
              0.0162 * body_mass * (0.265 * forearm_length)^2,
              0.0162 * body_mass * (0.121 * forearm_length)^2]
  - name: hand                    # lumped into the forearm: rigidly attached to its frame
    joint: forearm_pronation
    mass: 0.0061 * body_mass
    com: [0, 0, -(forearm_length + 0.7900 * hand_length)]
    inertia: [0.0061 * body_mass * (0.628 * hand_length)^2,
              0.0061 * body_mass * (0.513 * hand_length)^2,
              0.0061 * body_mass * (0.401 * hand_length)^2]

points:
  - name: shoulder
    joint: base
    position: [0, 0, 0]
  - name: elbow                   # elbow centre
    joint: elbow_flexion
    position: [0, 0, 0]
  - name: hand                    # wrist centre (what the paper compares)
    joint: forearm_pronation
    position: [0, 0, -forearm_length]

# Muscles: assumption. Seven antagonistic pairs, one signed net force F_j (N) each;
# tau = A F with constant moment arms (m), one entry per joint in joint order
# [shoulder_flexion, shoulder_abduction, shoulder_rotation, elbow_flexion, forearm_pronation].
# An entry may also be a list [c0, c1, c2, ...]: the polynomial c0 + c1 q + c2 q^2 in that joint's
# angle. The forces are redundant (7 for 5 torques): a fixed regularisation eps ||F||^2 keeps the
# lower level unique. The solves take eps from the problem file's `regularization` (default 1e-4,
# docs/dsl.md); the value below is an assumption, printed by `invoc model` but not used.
muscles:
  regularization: 1.0e-6
  pairs:
    - name: shoulder_flexor_extensor
      role: anterior / posterior deltoid
      moment_arms: [0.040, 0, 0, 0, 0]
    - name: shoulder_abductor_adductor
      role: middle deltoid / latissimus
      moment_arms: [0, 0.040, 0, 0, 0]
    - name: shoulder_rotators
      role: shoulder internal / external rotators
      moment_arms: [0, 0, 0.020, 0, 0]
    - name: elbow_flexor_extensor
      role: brachialis / triceps lateral head
      moment_arms: [0, 0, 0, 0.025, 0]
    - name: pronator_supinator
      role: pronator / supinator
      moment_arms: [0, 0, 0, 0, 0.010]
    - name: biarticular_long
      role: biceps long head / triceps long head
      moment_arms: [0.030, 0, 0, 0.030, 0]
    - name: biarticular_short
      role: biceps short head / coracobrachialis side
      moment_arms: [0, 0.020, 0, 0.020, 0]
