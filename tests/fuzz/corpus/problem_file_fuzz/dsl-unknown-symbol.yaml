model: planar-2link
discretization: {intervals: 4, duration: 1.0}
task: {start: {q: [0.3, 1.9]}, goal: {q: [0.9, 1.2]}}
costs:
  mine: {expression: "qd.elbow^2 + qdd_elbow"}
