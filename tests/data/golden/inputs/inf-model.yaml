name: one-link
joints:
  - { name: shoulder, axis: [0, 0, 1] }
bodies:
  - { name: arm, joint: shoulder, mass: 1/0, com: [0.1, 0, 0],
      inertia: [0, 0.01, 0.01] }
points:
  - { name: hand, joint: shoulder, position: [0.3, 0, 0] }
