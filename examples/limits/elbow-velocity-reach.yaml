# A planar reach whose optimal motion runs into the elbow's velocity limit: B1 (docs/benchmarks.md,
# planar 2-link, q(0) = (0.3, 1.9), q(T) = (0.9, 1.2), T = 1 s) with weights 0.6, 0.3, 0.1 of hand
# jerk, joint jerk and torque change and |elbow velocity| <= 1.05 rad/s (60 deg/s; without the
# limit the elbow peaks at 1.32 rad/s). Its motion is the recording of identify-elbow-velocity.yaml:
#
#   invoc solve examples/limits/elbow-velocity-reach.yaml --out results/elbow-velocity-reach
#   cp results/elbow-velocity-reach/trajectory.csv data/elbow-velocity-reach.csv
description: planar reach with an active elbow velocity limit (the truth of a limits example)
model: planar-2link
discretization: { intervals: 60, scheme: trapezoidal, duration: 1.0 }
task:
  start: { q: [0.3, 1.9] }
  goal:  { q: [0.9, 1.2] }
costs:
  hand_jerk:     { weight: 0.6 }
  joint_jerk:    { weight: 0.3 }
  torque_change: { weight: 0.1 }
bounds:
  joints: false
  velocities: true
  velocity_limits: [.inf, 1.05]   # rad/s: shoulder free, elbow 1.05
solver:
  ipopt: { tol: 1.0e-10 }
