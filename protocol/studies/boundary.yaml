# Boundary confirmation (paper Sec. V-A, Fig. 5(a)): DART-S (joint) versus DART at
# 40 deg / 13 m/s (confirmatory; paper 24/24 vs 0/24, Holm p = 0.0234 = 3 x 2/2^8, i.e. Holm
# over the three conditions), 35 deg / 15 and 16 m/s (descriptive: the paper's fail their
# speed-match gates). The paper's -0.6 m/s target offset at 35/16 compensates BeamNG's
# speed-controller overshoot; our P0 controller meets its target, so the target is 16 m/s.
# Stage 2 (docs/protocol.md, located conditions): the same contrast at the condition located
# by the stage-1 scan boundary_scan_stage1 (results/stage2.lock), confirmatory, in the same
# family. 8 x 3 per condition.
study: boundary
description: >
  DART versus DART-S (joint) at 40 deg / 13, 35 deg / 15 and 35 deg / 16 m/s, post-touchdown; 8 sessions x 3 pairs.
seed: 2016
noise: standard
sessions: 8
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
calibrated_by: calibration_full
conditions:
  - {id: a40_v13, terrain: tabletop_40, entry_speed_mps: 13.0}
  - {id: a35_v15, terrain: tabletop_35, entry_speed_mps: 15.0}
  - {id: a35_v16, terrain: tabletop_35, entry_speed_mps: 16.0}
  - {id: located, located_from: boundary_scan_stage1}
arms:
  - {id: dart, controller: dart}
  - {id: dart_s, controller: dart_s}
