# Boundary confirmation, stage 2 (docs/protocol.md, located conditions; paper Sec. V-A, Fig.
# 5(a)): DART versus DART-S at the paper's boundary condition 40°/13 m/s (prespecified
# replication) and at the condition located by the stage-1 scan boundary_scan_stage1
# (results/stage2.lock), in one claim family so that Holm covers both; forced static preset
# + DART beside them as the arm the scan located the boundary with (descriptive). DART-S
# embeds calibration_tabletop, whose support is 35° ± 0.5° at 12.5-13.5 m/s: at other points
# it abstains to DART by design. Added after stage 1 of the default profile had run (a
# recorded re-freeze, see the report's deviations). 8 sessions x 3 pairs per condition.
study: boundary_40_13
description: >
  DART, DART-S (on calibration_tabletop) and static preset + DART at 40 deg / 13 m/s and at
  the stage-1 located condition, post-touchdown; 8 sessions x 3 pairs.
seed: 1012
noise: standard
sessions: 8
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
calibrated_by: calibration_tabletop
conditions:
  - {id: a40_v13, terrain: tabletop_40, entry_speed_mps: 13.0}
  - {id: located, located_from: boundary_scan_stage1}
arms:
  - {id: dart, controller: dart}
  - {id: dart_s, controller: dart_s}
  - {id: preset_dart, controller: static_dart}
