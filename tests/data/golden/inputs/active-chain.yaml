name: long-chain
joints:
  - { name: j0, axis: [0, 0, 1] }
  - { name: j1, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j2, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j3, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j4, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j5, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j6, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j7, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j8, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j9, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j10, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j11, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j12, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j13, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j14, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j15, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j16, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j17, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j18, axis: [0, 0, 1], origin: [0.1, 0, 0] }
  - { name: j19, axis: [0, 0, 1], origin: [0.1, 0, 0] }
points:
  - { name: hand, joint: j19, position: [0.1, 0, 0] }
