# The sweep tests' identify file: B1-inverse (docs/benchmarks.md) on a coarser grid than the data's.
# planar-recording.csv is the B1-forward optimum at N = 50 (weights 0.5, 0.3, 0.2), written by
#
#   invoc solve examples/planar-reach.yaml --out /tmp/b1 && cp /tmp/b1/trajectory.csv planar-recording.csv
#
# identified here at N = 20 with the path distance (~0.1 s per identification).
description: sweep tests, planar 2-link arm, B1-inverse at N = 20
model: planar-2link
discretization: { intervals: 20, scheme: trapezoidal }
source:
  tracking: { file: planar-recording.csv }
costs:
  hand_jerk:     { reference: 25.0 }
  joint_jerk:    { reference: 666.666666666666667 }
  torque_change: { reference: 11.9047619047619048 }
regularization: 0
bounds: { joints: false, velocities: false }
identify:
  method: kkt
  distance: path
solver:
  ipopt: { tol: 1.0e-9 }
  max_iter: 300
