# geodesic with its smoothing switched off (epsilon 0): the integrand √(q̇ᵀM(q)q̇) has an infinite
# derivative at rest, and the initial guess starts and ends at rest, so the gradient is NaN at the
# starting point — Ipopt stops with invalid_number (tests/app/failure_cli_test.cc).
description: NaN at the starting point (geodesic, epsilon 0)
model: planar-2link
discretization: { intervals: 20, scheme: trapezoidal, duration: 1.0 }
task:
  start: { q: [0.3, 1.9] }
  goal:  { q: [0.9, 1.2] }
costs:
  geodesic: { weight: 1.0, epsilon: 0 }
bounds: { joints: false, velocities: false }
