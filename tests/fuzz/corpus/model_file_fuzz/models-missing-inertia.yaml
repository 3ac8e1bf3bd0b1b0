# bad: the second body has no inertia
name: bad
joints:
  - name: j1
    axis: [0, 0, 1]
  - name: j2
    axis: [0, 1, 0]
    origin: [0, 0, -0.3]
bodies:
  - name: b1
    joint: j1
    mass: 1.0
    com: [0, 0, -0.1]
    inertia: [0.01, 0.01, 0.001]
  - name: b2
    joint: j2
    mass: 1.0
    com: [0, 0, -0.1]
