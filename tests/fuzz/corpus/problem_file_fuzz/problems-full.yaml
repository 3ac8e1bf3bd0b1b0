# Every section of a forward problem file, with values other than the defaults.
description: a test file with every forward-problem section
model: human-arm
parameters: { body_mass: 80 }
discretization:
  intervals: 30
  scheme: hermite-simpson
  duration: 0.8
task:
  start: { q: [0.3, 0.2, 0.0, 1.4, 0.0] }
  goal:  { hand: [0.40, -0.16, -0.05] }
costs:
  hand_jerk: { weight: 0.7 }
  planar_hand_jerk: { weight: 0.3, axes: [x, z], reference: 2.5 }
regularization: 1.0e-7
bounds: { joints: true, velocities: false }
solver:
  ipopt: { tol: 1.0e-9, mu_strategy: adaptive }
  max_iter: 200
  max_cpu_time: 30
