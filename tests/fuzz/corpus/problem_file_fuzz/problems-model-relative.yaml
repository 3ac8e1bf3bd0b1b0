# The model given as a path relative to this file's folder.
model: ../models/three-link.yaml
discretization: { intervals: 10, duration: 1.0 }
task:
  start: { q: [0.3, 1.9, 0.1] }
  goal:  { q: [0.9, 1.2, 0.2] }
costs: [joint_jerk]
