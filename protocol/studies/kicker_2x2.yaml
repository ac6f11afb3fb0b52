# 2 x 2 radius x arc length at n(v) ~ 0 (paper Sec. V-D: R = 35 / 22 m, arc 3.05 / 4.89 m; the
# adverse shift persists on the short R = 35 m arc, -10.0 deg/s, reappears on the long R = 22 m
# arc, -6.4 deg/s, and the short R = 22 m lip stays benign): natural versus static nose-up preset
# at v* of each radius (17.96 -> 18 and 14.2 m/s), 10 x 3 per cell.
study: kicker_2x2
description: >
  20 deg kicker, R = 35 / 22 m x arc 3.05 / 4.89 m at n(v) ~ 0: natural versus static nose-up preset; 10 sessions x 3 pairs.
seed: 2022
noise: standard
sessions: 10
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
conditions:
  - {id: r35_arc305, terrain: kicker_20_r35_arc305, entry_speed_mps: 18.0}
  - {id: r35_arc489, terrain: kicker_20_r35_arc489, entry_speed_mps: 18.0}
  - {id: r22_arc305, terrain: kicker_20_r22_arc305, entry_speed_mps: 14.2}
  - {id: r22_arc489, terrain: kicker_20_r22_arc489, entry_speed_mps: 14.2}
arms:
  - {id: natural, controller: neutral}
  - {id: preset, controller: static_nose_up}
