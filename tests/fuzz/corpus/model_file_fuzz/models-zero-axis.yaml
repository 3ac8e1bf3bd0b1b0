# bad: zero joint axis
name: bad
joints:
  - name: j1
    axis: [0, 0, 1]
  - name: j2
    axis: [0, 0, 0]
