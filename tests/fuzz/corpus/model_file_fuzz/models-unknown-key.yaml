# bad: 'intertia' for 'inertia' in bodies[0]
name: bad
joints:
  - name: j1
    axis: [0, 0, 1]
bodies:
  - name: b1
    joint: j1
    mass: 1.0
    intertia: [0.01, 0.01, 0.001]
    com: [0, 0, -0.1]
