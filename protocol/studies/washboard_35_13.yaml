# Washboard run-up before the 35 deg tabletop at 13 m/s (paper Sec. V-C: DART, selector
# fallback and forced preset 24/24 each; the prespecified selector-versus-forced contrast is
# zero): DART, DART-S joint (abstains to DART on the roughness flag) and DART-S forced preset
# (static), 8 x 3.
study: washboard_35_13
description: >
  Washboard 35 deg tabletop, 13 m/s: DART, DART-S (fallback on rough run-up), DART-S forced preset; 8 sessions x 3 pairs.
seed: 2018
noise: standard
sessions: 8
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
calibrated_by: calibration_full
conditions:
  - {id: wb35_v13, terrain: washboard_35, entry_speed_mps: 13.0}
arms:
  - {id: dart, controller: dart}
  - {id: dart_s, controller: dart_s}
  - {id: forced, controller: dart_s, params: {selector: {variant: forced_preset, forced_action: static}}}
