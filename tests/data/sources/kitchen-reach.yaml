# One reach of the synthetic TUM Kitchen set as the recording of an identify file
# (dsl/source_registry.h, tests/dsl/CMakeLists.txt): the poses file segmented by its labels and
# resampled to 50 Hz exactly as a cluster file's source does, then reach 0. The problem is
# examples/kitchen-identify.yaml's.
description: one synthetic kitchen reach, weights identified from the hand path
model: human-arm
discretization: { intervals: 20, scheme: trapezoidal }
source:
  tracking:
    file: ../../../data/synthetic-kitchen/poses.csv
    format: tum-kitchen
    segmentation: labels
    rate: 50
    segment: 0
costs: [hand_jerk, joint_jerk, torque_change]
identify:
  method: kkt
  distance: path
  smoothing: 10
  smoothing_rest_ends: true
solver:
  ipopt: { tol: 1.0e-8 }
