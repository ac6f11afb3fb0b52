# Takeoff-only versus both ends (paper Table I: +7.0 vs +7.4 deg at 20 deg, +8.6 vs +13.0 deg
# at 35 deg): the nose-up preset held through flight and landing (both ends: airborne_u null,
# the ground command is held) or released to neutral at liftoff (takeoff only: airborne_u
# = 0), each against the natural jump, 20 deg tabletop, 13 m/s, N = 30 = 10 x 3.
# At 20 deg the arms natural / preset_both are also the rho = 15 % point of stroke scaling.
study: ends_20_13
description: >
  20 deg tabletop, 13 m/s: natural, preset held to landing, preset released at liftoff; 10 sessions x 3 pairs.
seed: 2004
noise: standard
sessions: 10
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
conditions:
  - {id: a20_v13, terrain: tabletop_20, entry_speed_mps: 13.0}
arms:
  - {id: natural, controller: neutral}
  - {id: preset_both, controller: static_nose_up}
  - {id: preset_takeoff, controller: static_nose_up, params: {airborne_u: [0.0, 0.0, 0.0, 0.0]}}
