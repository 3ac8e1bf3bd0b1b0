# Planar two-link arm: shoulder and elbow flexion in the horizontal plane, no gravity — the
# classical test arm whose closed-form dynamics check the recursive Newton-Euler code.
# Values: Table 1 of J Neurosci 2009 29(40):12606 (PMC2784227), see docs/models.md.
# Frames: base at the shoulder, x forward, y left, z up; both joints turn about z; zero pose: the
# arm stretched along x.
name: planar-2link-slow
description: the planar 2-link arm with joint speeds limited to 0.1 rad/s (tests of infeasible reaches)

parameters:
  l1: 0.31        # upper arm length (m), source above
  l2: 0.34        # forearm length (m), source above
  m1: 1.93        # kg, source above
  m2: 1.52        # kg, source above
  I1: 0.04        # kg m^2 about the COM, source above
  I2: 0.06        # kg m^2 about the COM, source above

gravity: [0, 0, 0]   # horizontal plane: gravity does no work

joints:
  - name: shoulder
    axis: [0, 0, 1]
    velocity: 0.1
  - name: elbow
    axis: [0, 0, 1]
    origin: [l1, 0, 0]
    velocity: 0.1

# COM at half length: assumption. Only Izz enters planar motion; the other principal
# moments (0 about the link, Izz across it) are an assumption that keeps the tensor physical.
bodies:
  - name: upper_arm
    joint: shoulder
    mass: m1
    com: [l1 / 2, 0, 0]
    inertia: [0, I1, I1]
  - name: forearm
    joint: elbow
    mass: m2
    com: [l2 / 2, 0, 0]
    inertia: [0, I2, I2]

points:
  - name: shoulder
    joint: base
  - name: elbow
    joint: elbow
    position: [0, 0, 0]
  - name: hand
    joint: elbow
    position: [l2, 0, 0]
