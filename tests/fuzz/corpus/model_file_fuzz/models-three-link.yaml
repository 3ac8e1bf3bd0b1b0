# YAML twin of three-link.urdf (tests/models/urdf_import_test.cc): the same joints, origins
# (xyz + rpy), axes and inertias, written by hand from the URDF.
name: three-link
gravity: [0, 0, -9.81]
joints:
  - name: j1
    origin: [0, 0.05, 0]
    rpy: [0.3, 0, 0]
    axis: [0, 1, 0]
    lower: -1.5
    upper: 2.5
  - name: j1_fixed
    origin: [0, 0, -0.28]
    rpy: [0, 0.2, 0.1]
    axis: [0, 0, 1]
    active: false
    value: 0
  - name: j2
    origin: [0.01, 0, 0]
    rpy: [0, 0, 0.4]
    axis: [1, 0, 1]        # normalised by the loader, as by the importer
    lower: -2
    upper: 2
  - name: j3
    origin: [0, 0, -0.26]
    rpy: [-0.1, 0.2, 0.3]
    axis: [0, 0, 1]
bodies:
  - name: upper
    joint: j1
    mass: 1.7
    com: [0.01, -0.02, -0.12]
    inertia: [0.011, 0.001, -0.0005, 0.012, 0.0007, 0.004]
  - name: fore
    joint: j2
    mass: 1.1
    com: [0.0, 0.03, -0.1]
    inertia: [0.007, 0.0, 0.0002, 0.0065, -0.0003, 0.0021]
  - name: hand
    joint: j3
    mass: 0.4
    com: [0.02, 0, -0.04]
    inertia: [0.0004, 0, 0, 0.0005, 0, 0.0003]
points:
  - name: hand
    joint: j3
