# For comparison, the paper's problem: identify-elbow-velocity.yaml with
# `identify.lower_level_limits: false`. The limit is declared (bounds) but the lower level does not
# keep it; its motion cannot reproduce the recording's elbow-speed plateau, the weights found are
# wrong (about 0.15, 0.83, 0.02 against 0.6, 0.3, 0.1) and result.json's `limits.violated` names
# the elbow velocity, with a warning on the terminal.
#
#   invoc identify examples/limits/identify-elbow-velocity-unbounded.yaml
description: the same identification without the limit in the lower level (the paper's problem)
model: planar-2link
discretization: { intervals: 40, scheme: trapezoidal }
source:
  tracking: { file: ../../data/elbow-velocity-reach.csv }
costs: [hand_jerk, joint_jerk, torque_change]
bounds:
  joints: false
  velocities: true
  velocity_limits: [.inf, 1.05]
identify:
  method: kkt
  distance: time
  initial_weights: equal
  smoothing: 0             # exact data (a forward solve): nothing to smooth
  lower_level_limits: false # the paper's problem: the limit is only checked afterwards
solver:
  ipopt: { tol: 1.0e-10 }
