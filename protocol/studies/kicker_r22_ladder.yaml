# Held-out mechanism ladder on the 20 deg kicker, R = 22 m (paper Fig. 6(a): v* = 14.2 m/s, no
# adverse band; Delta omega positive at 12 and 13 m/s, +6.3 / +4.3 deg/s, p <= 0.04): natural
# versus static nose-up preset at 11/12/13/14.2/15.5 m/s (the paper does not list the ladder's
# speeds; these bracket v*), arc 3.05 m (the paper's "short R = 22 m lip"), 10 x 3 per speed.
study: kicker_r22_ladder
description: >
  20 deg kicker, R = 22 m, arc 3.05 m, 11 ... 15.5 m/s: natural versus static nose-up preset; 10 sessions x 3 pairs.
seed: 2021
noise: standard
sessions: 10
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
conditions:
  - {id: k_v11, terrain: kicker_20_r22_arc305, entry_speed_mps: 11.0}
  - {id: k_v12, terrain: kicker_20_r22_arc305, entry_speed_mps: 12.0}
  - {id: k_v13, terrain: kicker_20_r22_arc305, entry_speed_mps: 13.0}
  - {id: k_v14_2, terrain: kicker_20_r22_arc305, entry_speed_mps: 14.2}
  - {id: k_v15_5, terrain: kicker_20_r22_arc305, entry_speed_mps: 15.5}
arms:
  - {id: natural, controller: neutral}
  - {id: preset, controller: static_nose_up}
