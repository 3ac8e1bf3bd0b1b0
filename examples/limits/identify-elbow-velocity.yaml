# Identification with a limit in the lower level (docs/method.md, "Limits in the lower level"):
# the recording of elbow-velocity-reach.yaml (N = 60, weights 0.6, 0.3, 0.1, elbow velocity
# limited to 1.05 rad/s and at that limit for a third of the motion), identified on a coarser
# grid (N = 40) with the same limit in the lower level. The KKT NLP is then an MPCC, solved by
# Scholtes' relaxation; the weights come back within 0.03 in L1. The same file with
# `lower_level_limits: false` (identify-elbow-velocity-unbounded.yaml) is the paper's problem
# and finds (0.15, 0.83, 0.02), whose motion breaks the limit — result.json's `limits` says so.
#
#   invoc identify examples/limits/identify-elbow-velocity.yaml
#   invoc identify examples/limits/identify-elbow-velocity.yaml --method nested
description: weights identified with the elbow velocity limit in the lower level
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
  lower_level_limits: true # the default with a bounds block
solver:
  ipopt: { tol: 1.0e-10 }
