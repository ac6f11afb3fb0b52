# 35 deg / 16 m/s factorial (paper Fig. 5(b): neutral and DART 0/24, preset-only 14/24,
# outcome-only, budget-only and joint DART-S 24/24; interaction +0.417, p = 0.0625): six arms,
# 8 x 3. The prespecified preset x airborne interaction is the weighted contrast
# fx_ok_interaction (protocol/claims/factorial_35_16.yaml) over the pairs of the four arms
# joint, preset, dart and neutral; the two-arm rows are descriptive.
study: factorial_35_16
description: >
  35 deg tabletop, 16 m/s: neutral, DART, preset only, DART-S outcome-only, budget-only, joint; 8 sessions x 3 pairs.
seed: 2017
noise: standard
sessions: 8
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
calibrated_by: calibration_full
conditions:
  - {id: a35_v16, terrain: tabletop_35, entry_speed_mps: 16.0}
arms:
  - {id: neutral, controller: neutral}
  - {id: dart, controller: dart}
  - {id: preset, controller: static_nose_up}
  - {id: outcome_only, controller: dart_s_outcome_only}
  - {id: budget_only, controller: dart_s_budget_only}
  - {id: joint, controller: dart_s}
