# CI: a 2 x 2 boundary-location scan (stage 1; docs/protocol.md, located conditions) on the
# ci jump geometry (1 m rise, 5 m fillet): 20° and 25° faces at 7.5 and 8.5 m/s, DART versus
# static preset + DART, so the workflow tests build boundary.parquet, apply the
# preregistered selection rule and write the stage-2 lock. The thresholds admit every point
# (the ci jump is too small for DART to fail), so the rule always chooses one (largest gap,
# then lowest speed and angle) and ci_stage2 runs a located condition; the "no boundary
# found" branch is the default profile's and the unit tests'.
study: ci_boundary
description: boundary scan, 2 angles x 2 speeds, DART vs static preset + DART, 2 x 1 pair
seed: 9021
noise: standard
sessions: 2
pairs_per_session: 1
timeout_s: 10.0
physics_dt_s: 0.001
boundary:
  baseline_arm: dart
  treatment_arm: static_dart
  endpoint: post_touchdown_ok
  selection: {kind: largest_success_gap, max_baseline_rate: 1.0, min_treatment_rate: 0.0}
conditions:
  - id: a20_r1_v7_5
    terrain: tabletop_20
    terrain_overrides: {rise_m: 1.0, fillet_radius_m: 5.0, gap_m: 5.0}
    entry_speed_mps: 7.5
  - id: a20_r1_v8_5
    terrain: tabletop_20
    terrain_overrides: {rise_m: 1.0, fillet_radius_m: 5.0, gap_m: 5.0}
    entry_speed_mps: 8.5
  - id: a25_r1_v7_5
    terrain: tabletop_25
    terrain_overrides: {rise_m: 1.0, fillet_radius_m: 5.0, gap_m: 5.0}
    entry_speed_mps: 7.5
  - id: a25_r1_v8_5
    terrain: tabletop_25
    terrain_overrides: {rise_m: 1.0, fillet_radius_m: 5.0, gap_m: 5.0}
    entry_speed_mps: 8.5
arms:
  - {id: dart, controller: dart}
  - {id: static_dart, controller: static_dart}
