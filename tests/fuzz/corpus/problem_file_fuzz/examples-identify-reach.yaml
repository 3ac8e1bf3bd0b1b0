# The human arm (B2 of docs/benchmarks.md): the reach of examples/reach-mixed.yaml (hand jerk 0.25,
# joint jerk 0.45, torque change 0.30, N = 40), recorded by
#
#   invoc solve examples/reach-mixed.yaml --out results/reach-mixed
#   cp results/reach-mixed/trajectory.csv data/human-reach.csv
#
# and identified from its hand path alone, at equal arc length, on another grid (N = 25). Start
# and goal postures come from the recording's q_<joint> columns, the duration from its times.
# Off the data's grid the weights come back only approximately: the report's identifiability
# section names the weakest direction of the weights.
#
#   invoc identify examples/identify-reach.yaml
#   invoc identify examples/identify-reach.yaml --method nested-gradient
description: human-arm reach, weights identified from the recorded hand path
model: human-arm
discretization: { intervals: 25, scheme: trapezoidal }
source:
  tracking: { file: ../data/human-reach.csv }
costs: [hand_jerk, joint_jerk, torque_change]
identify:
  method: kkt
  distance: path
solver:
  ipopt: { tol: 1.0e-8 }
