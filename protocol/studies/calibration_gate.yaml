# Calibration of the DART speed gate for selector_execution (paper Sec. III-C, Table I
# "selector execution"; docs/platform.md, controllers: the DART speed gate passes,
# reshapes or refuses). The gate needs a tabulated
# entry speed where the natural DART jump fails: in calibration_full (21 points, 20-45 deg
# at 10-16.5 m/s) DART lands every run, so no row of it would refuse. A full-profile
# boundary scan of an earlier commit showed DART failing at 40-45 deg / 8-8.5 m/s, but
# those failures were the tyre's lip-vertex sign error fixed in commit 5335475 (the car
# "landed" on the lip); with the fix DART lands every cell of the default scan (30-45 deg
# at 8-16 m/s). Single noiseless development runs of the fixed simulator (DART, 40 deg
# tabletop) landed at 7 m/s (first-contact pitch -21 deg) and failed at 6 m/s (-49 deg,
# beyond the 35 deg bound); 45 deg alike. Points, fixed from those development runs before
# this study ran: 40 deg at 6 m/s (the expected refusal row; below the paper's 9-19.5 m/s
# approach range, ours: the only failing region we know of) and at 12.5 / 13 / 13.5 m/s (the
# expected pass rows, bracketing the 13 m/s condition as the selector's baseline needs).
# Arms: the DART arm (the gate table's runs) and static preset + DART (the selector's
# calmap/outcome rows; the timed entry is not calibrated here, so DART-S finds no timed
# support). N per point 2 x 3 as every calibration (ours).
study: calibration_gate
description: >
  DART and static preset + DART at four points of the 3 m tabletop class at 40 deg (6,
  12.5, 13, 13.5 m/s), 2 sessions x 3 pairs; yields the speed gate's table (gate.parquet)
  besides calmap / outcome / baseline.
seed: 2034
noise: standard
sessions: 2
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
calibration:
  profile_classes: {tabletop_40: tabletop}
  outcome_rule: {min_success_difference: 2, min_preset_rate: 0.8}
  # feasible iff >= 0.8 of the point's DART runs land (post-touchdown criterion): the rate
  # the outcome rule asks of a preset, asked of the DART jump. Ours: the paper gives none.
  gate_rule: {min_success_rate: 0.8}
conditions:
  - {id: a40_v6, terrain: tabletop_40, entry_speed_mps: 6.0}
  - {id: a40_v12_5, terrain: tabletop_40, entry_speed_mps: 12.5}
  - {id: a40_v13, terrain: tabletop_40, entry_speed_mps: 13.0}
  - {id: a40_v13_5, terrain: tabletop_40, entry_speed_mps: 13.5}
arms:
  - {id: dart, controller: dart}
  - {id: static_dart, controller: static_dart}
