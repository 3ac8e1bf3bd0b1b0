# A reach the arm cannot make: planar-reach.yaml's postures (0.6 and 0.7 rad apart) in 1 s with
# joint speeds bounded by 0.1 rad/s (the model), so |Δq| ≤ 0.1 rad — contradictory bounds.
# Ipopt ends with a locally infeasible or a restoration failure (tests/app/failure_cli_test.cc).
description: contradictory bounds, planar arm too slow for the reach
model: planar-slow-model.yaml
discretization: { intervals: 20, scheme: trapezoidal, duration: 1.0 }
task:
  start: { q: [0.3, 1.9] }
  goal:  { q: [0.9, 1.2] }
costs:
  joint_jerk: { weight: 1.0 }
bounds: { joints: false, velocities: true }
