# DART vs static preset + DART at the 35° tabletop, 13 m/s, post-touchdown criterion.
study: post_touchdown_35_13
description: >
  35 deg tabletop fillet ramp, 3 m rise, 13 m/s: DART (neutral ground action) versus the
  static nose-up preset followed by DART, post-touchdown criterion; 8 sessions x 3 pairs.
seed: 1003
noise: standard
sessions: 8
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
conditions:
  - {id: a35_v13, terrain: tabletop_35, entry_speed_mps: 13.0}
arms:
  - {id: dart, controller: dart}
  - {id: preset_dart, controller: static_dart}
