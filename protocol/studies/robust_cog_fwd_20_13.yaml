# Platform robustness (paper Table I: mass +-20 %, CoG forward, N = 30; Delta_land +6.5 ... +7.5
# deg, all p < 1e-4, versus +7.4 nominal): natural versus static nose-up preset with
# chassis COM 0.10 m forward (the paper gives no magnitude; our choice), 20 deg tabletop, 13 m/s (the nominal is ends_20_13), 10 x 3.
study: robust_cog_fwd_20_13
description: >
  20 deg tabletop, 13 m/s, chassis COM 0.10 m forward (the paper gives no magnitude; our choice): natural versus static nose-up preset; 10 sessions x 3 pairs.
seed: 2008
noise: standard
sessions: 10
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
vehicle_overrides: {geometry: {cog_forward_m: 0.10}}
conditions:
  - {id: a20_v13, terrain: tabletop_20, entry_speed_mps: 13.0}
arms:
  - {id: natural, controller: neutral}
  - {id: preset, controller: static_nose_up}
