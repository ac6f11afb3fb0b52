# Nose-down mirror at 20 deg / 13 m/s (paper Sec. V-B: 6.7 deg landing-pitch degradation; pass
# rate 1.0 -> 0.067): the mirrored command (-1, -1, +1, +1) versus the natural jump, 10 x 3.
study: nose_down_20_13
description: >
  20 deg tabletop, 13 m/s: natural versus the nose-down mirror; 10 sessions x 3 pairs.
seed: 2010
noise: standard
sessions: 10
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
conditions:
  - {id: a20_v13, terrain: tabletop_20, entry_speed_mps: 13.0}
arms:
  - {id: natural, controller: neutral}
  - {id: nose_down, controller: static_nose_down}
