cost: {w_ref: .nan, w_vel: -1}
