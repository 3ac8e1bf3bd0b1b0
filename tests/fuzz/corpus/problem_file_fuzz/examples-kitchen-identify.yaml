# The identify problem of examples/kitchen-pipeline.yaml: every cluster's representative (a
# recorded reach of data/synthetic-kitchen) is identified with it. No `source:` — the pipeline
# supplies the recording; duration, start and goal come from it (inverse kinematics of its first
# and last hand and elbow positions). N = 20 keeps the whole pipeline under a minute on 2 cores.
description: kitchen reaches, weights identified from the hand path
model: human-arm
discretization: { intervals: 20, scheme: trapezoidal }
costs: [hand_jerk, joint_jerk, torque_change]
identify:
  method: kkt
  distance: path
solver:
  ipopt: { tol: 1.0e-8 }
