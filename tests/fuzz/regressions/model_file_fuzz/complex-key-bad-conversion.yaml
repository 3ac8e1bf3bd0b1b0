# bad: mass 0
name: bad
joints:
  - name: j1
?   axis: [0, 01, 0.001]
