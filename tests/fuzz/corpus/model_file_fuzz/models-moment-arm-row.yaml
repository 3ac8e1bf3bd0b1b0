# bad: a moment-arm row with 3 entries for 2 active joints
name: bad
joints:
  - name: j1
    axis: [0, 0, 1]
  - name: j2
    axis: [0, 1, 0]
muscles:
  pairs:
    - name: flexor
      moment_arms: [0.04, 0, 0.02]
