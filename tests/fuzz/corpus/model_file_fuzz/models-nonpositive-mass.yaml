# bad: mass 0
name: bad
joints:
  - name: j1
    axis: [0, 0, 1]
bodies:
  - name: b1
    joint: j1
    mass: 0
    com: [0, 0, -0.1]
    inertia: [0.01, 0.01, 0.001]
