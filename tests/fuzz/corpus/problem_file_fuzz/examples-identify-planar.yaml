# B1-inverse (docs/benchmarks.md) on the data's own grid: the planar 2-link reach of
# examples/planar-reach.yaml (weights 0.5, 0.3, 0.2 of hand jerk, joint jerk and torque change,
# the benchmark's fixed term scales), recorded by
#
#   invoc solve examples/planar-reach.yaml --out results/planar-reach
#   cp results/planar-reach/trajectory.csv data/planar-reach.csv
#
# and identified back from equal initial weights. Same grid and exact data: the weights come
# back to ~1e-5, the RMSD is ~1e-5 mm. Duration, start and goal come from the recording (its
# first and last q_<joint> rows).
#
#   invoc identify examples/identify-planar.yaml
description: B1-inverse, planar 2-link arm, weights identified from a solved reach
model: planar-2link
discretization: { intervals: 50, scheme: trapezoidal }
source:
  tracking: { file: ../data/planar-reach.csv }
costs:
  hand_jerk:     { reference: 25.0 }                # 1 / 4.0e-2, as in planar-reach.yaml
  joint_jerk:    { reference: 666.666666666666667 } # 1 / 1.5e-3
  torque_change: { reference: 11.9047619047619048 } # 1 / 8.4e-2
regularization: 0
identify:
  method: kkt              # kkt | nested | nested-gradient
  distance: time           # the same grid: compare at equal times
  initial_weights: equal
solver:
  ipopt: { tol: 1.0e-10 }
