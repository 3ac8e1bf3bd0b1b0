model: &m [*m]
costs: [hand_jerk]
