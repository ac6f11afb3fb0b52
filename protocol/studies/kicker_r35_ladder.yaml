# Mechanism ladder on the 20 deg convex-lip kicker, R = 35 m (paper Fig. 6(a): adverse takeoff
# pitch-rate shifts -6.6 / -7.8 deg/s at 16.5 / 18 m/s, none at 13, 15, 19.5; v* = 17.96 m/s):
# natural versus static nose-up preset at 13/15/16.5/18/19.5 m/s, N = 30 = 10 x 3 per speed.
# Arc 4.89 m (the paper's "short R = 35 m arc" of the 2 x 2 is 3.05 m, so the reference lip is
# the long one). The paper's one-sided Wilcoxon / sign tests over pairs are replaced by the
# protocol's session sign-flip test (docs/statistics.md).
study: kicker_r35_ladder
description: >
  20 deg kicker, R = 35 m, arc 4.89 m, 13 ... 19.5 m/s: natural versus static nose-up preset; 10 sessions x 3 pairs.
seed: 2020
noise: standard
sessions: 10
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
conditions:
  - {id: k_v13, terrain: kicker_20_r35_arc489, entry_speed_mps: 13.0}
  - {id: k_v15, terrain: kicker_20_r35_arc489, entry_speed_mps: 15.0}
  - {id: k_v16_5, terrain: kicker_20_r35_arc489, entry_speed_mps: 16.5}
  - {id: k_v18, terrain: kicker_20_r35_arc489, entry_speed_mps: 18.0}
  - {id: k_v19_5, terrain: kicker_20_r35_arc489, entry_speed_mps: 19.5}
arms:
  - {id: natural, controller: neutral}
  - {id: preset, controller: static_nose_up}
