# The identify problem of examples/kitchen-pipeline.yaml: every cluster (all its recorded reaches
# of data/synthetic-kitchen, jointly) is identified with it. No `source:` — the pipeline supplies
# the recordings; each one's duration, start and goal come from it (inverse kinematics of the
# first and last hand and elbow positions of its smoothed recording). N = 20 keeps the whole
# pipeline at ~12 s on 2 cores (on exact data N = 40, the generator's grid, differs by ≤ 0.02
# in L1: docs/method.md, "Noisy recordings").
description: kitchen reaches, weights identified from the hand path
model: human-arm
discretization: { intervals: 20, scheme: trapezoidal }
costs: [hand_jerk, joint_jerk, torque_change]
identify:
  method: kkt
  distance: path        # the set is time-warped: compare paths, not timings
  smoothing: 10         # polynomial degree of the fit that replaces each noisy recording
  smoothing_rest_ends: true
solver:
  ipopt: { tol: 1.0e-8 }
