# CI: calibration of the ci jump (20° face, 1 m rise) at 7.5 and 8.5 m/s, so the workflow
# tests build the calmap/outcome/baseline tables and run a selector study between the two
# points (speed interpolation of the baseline, inverse-distance CalMap). The lenient
# outcome rule lets the interval screen decide.
study: ci_calibration
description: DART, static preset + DART and timed preset + DART at the ci jump, 2 x 1 pair
seed: 9011
noise: standard
sessions: 2
pairs_per_session: 1
timeout_s: 10.0
physics_dt_s: 0.001
calibration:
  profile_classes: {tabletop_20: ci_tabletop_r1}
  outcome_rule: {min_success_difference: 0, min_preset_rate: 0.0}
conditions:
  - id: a20_r1_v7_5
    terrain: tabletop_20
    terrain_overrides: {rise_m: 1.0, fillet_radius_m: 5.0, runup_m: 25.0, gap_m: 5.0}
    entry_speed_mps: 7.5
  - id: a20_r1_v8_5
    terrain: tabletop_20
    terrain_overrides: {rise_m: 1.0, fillet_radius_m: 5.0, runup_m: 25.0, gap_m: 5.0}
    entry_speed_mps: 8.5
arms:
  - {id: dart, controller: dart}
  - {id: static_dart, controller: static_dart}
  - {id: timed_dart, controller: timed_dart}
