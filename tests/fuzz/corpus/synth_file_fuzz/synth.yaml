# A small synthetic kitchen set (invoc synth, docs/sources.md): three motion types, each the
# optimal reach of the human-arm model under its own hidden weights, for 4 subjects standing at
# different places and headings, with time warping and 2 mm tracker noise, written in the TUM
# Kitchen layout. Regenerate with
#   invoc synth data/synthetic-kitchen/synth.yaml --out data/synthetic-kitchen
description: kitchen-like reaches with known weights (cupboard, table, drawer)
model: human-arm
seed: 2011
intervals: 40
tracker:
  rate: 25          # Hz, the TUM Kitchen frame rate
  noise_mm: 2.0     # Gaussian, per coordinate
  joints: { hand: HAR, elbow: UAR, shoulder: SBR, left_shoulder: SBL }
subjects:
  count: 4
  repetitions: 1
  start_q: [0.3, 0.2, 0.0, 1.4, 0.0]   # rad: forearm forward, hand near the hip
  start_spread: 0.05                   # rad, uniform per joint
  goal_spread: 0.03                    # m, uniform per axis
  duration_spread: 0.1                 # relative
  time_warp: 0.3                       # w(s) = s - (a/pi) sin(pi s), |a| <= 0.3
  rest: 0.4                            # s still before and after each reach
  shoulder: [1.5, 2.0, 1.4]            # m, world
  position_spread: 0.4                 # m
  heading_spread: 180                  # degrees
motions:
  cupboard:   # up and forward into a wall cupboard
    goal: [0.30, -0.10, 0.30]
    duration: 1.1
    weights: { hand_jerk: 0.6, joint_jerk: 0.3, torque_change: 0.1 }
  table:      # forward onto the table top
    goal: [0.45, -0.10, -0.10]
    duration: 0.9
    weights: { hand_jerk: 0.2, joint_jerk: 0.2, torque_change: 0.6 }
  drawer:     # down into a drawer
    goal: [0.30, -0.20, -0.35]
    duration: 1.0
    weights: { hand_jerk: 0.1, joint_jerk: 0.7, torque_change: 0.2 }
solver:
  max_iter: 500
  ipopt: { tol: 1.0e-8 }
