# Boundary location, stage 1 (docs/protocol.md, located conditions): where on this platform
# does DART alone fail and the forced preset + DART recover? A screening scan over ramp
# angle x entry speed on the 3 m tabletops, DART versus static nose-up preset + DART,
# post-touchdown criterion. Grid fixed before any scan data: the paper's speeds 13 and 16
# m/s, the 8-8.5 m/s band where a prototype of this platform saw DART fail, and 10 m/s
# between; the paper's 35 and 40 degree faces with 30 and 45 around them. The selection rule
# picks the located condition; results/stage2.lock fixes it with the stage-1 data hash.
study: boundary_scan_stage1
description: >
  Stage-1 boundary scan, 4 ramp angles x 5 entry speeds, DART vs static preset + DART,
  post-touchdown criterion; 2 sessions x 2 pairs per grid point (screening, not
  confirmatory).
seed: 7101
noise: standard
sessions: 2
pairs_per_session: 2
timeout_s: 30.0
physics_dt_s: 0.001
boundary:
  baseline_arm: dart
  treatment_arm: preset_dart
  endpoint: post_touchdown_ok
  selection: {kind: largest_success_gap, max_baseline_rate: 0.25, min_treatment_rate: 0.75}
conditions:
  - {id: a30_v8, terrain: tabletop_30, entry_speed_mps: 8.0}
  - {id: a30_v8_5, terrain: tabletop_30, entry_speed_mps: 8.5}
  - {id: a30_v10, terrain: tabletop_30, entry_speed_mps: 10.0}
  - {id: a30_v13, terrain: tabletop_30, entry_speed_mps: 13.0}
  - {id: a30_v16, terrain: tabletop_30, entry_speed_mps: 16.0}
  - {id: a35_v8, terrain: tabletop_35, entry_speed_mps: 8.0}
  - {id: a35_v8_5, terrain: tabletop_35, entry_speed_mps: 8.5}
  - {id: a35_v10, terrain: tabletop_35, entry_speed_mps: 10.0}
  - {id: a35_v13, terrain: tabletop_35, entry_speed_mps: 13.0}
  - {id: a35_v16, terrain: tabletop_35, entry_speed_mps: 16.0}
  - {id: a40_v8, terrain: tabletop_40, entry_speed_mps: 8.0}
  - {id: a40_v8_5, terrain: tabletop_40, entry_speed_mps: 8.5}
  - {id: a40_v10, terrain: tabletop_40, entry_speed_mps: 10.0}
  - {id: a40_v13, terrain: tabletop_40, entry_speed_mps: 13.0}
  - {id: a40_v16, terrain: tabletop_40, entry_speed_mps: 16.0}
  - {id: a45_v8, terrain: tabletop_45, entry_speed_mps: 8.0}
  - {id: a45_v8_5, terrain: tabletop_45, entry_speed_mps: 8.5}
  - {id: a45_v10, terrain: tabletop_45, entry_speed_mps: 10.0}
  - {id: a45_v13, terrain: tabletop_45, entry_speed_mps: 13.0}
  - {id: a45_v16, terrain: tabletop_45, entry_speed_mps: 16.0}
arms:
  - {id: dart, controller: dart}
  - {id: preset_dart, controller: static_dart}
