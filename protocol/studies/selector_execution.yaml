# Selector execution (paper Table I: "pass-through/refuse/prepare: 30/30 decisions; 30/30
# stopped, median margin 7.3 m; prepare 28/30 vs independent reference 0/115"; Sec.
# III-C): the DART speed gate with calibration_gate's table, N = 30 = 10 x 3 per condition
# as the paper. 40 deg / 13 m/s is the expected pass-through (DART landed every run there,
# calibration_full and boundary_scan_stage1), 40 deg / 6 m/s the expected refusal (DART
# failed there in development runs, calibration_gate's comment; the gate brakes to a stop
# before the lip and records stop_margin_m). Which branch runs is the gate table's, i.e. calibration_gate's data:
# these expectations are ours and the report counts what happened. Arms: gated DART and
# gated DART-S (the gate runs before the selector; a refusal makes no selector request).
# "Prepare" needs a preset the outcome rule qualifies; where DART lands every pair it
# qualifies none, so DART-S is expected to fall back to DART at 40 / 13.
study: selector_execution
description: >
  Gated DART and gated DART-S at 40 deg / 13 m/s (pass) and 40 deg / 6 m/s (refuse), gate
  table from calibration_gate, 10 sessions x 3 pairs (the report's selector-execution
  summary; no contrasts).
seed: 2033
noise: standard
sessions: 10
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
calibrated_by: calibration_gate
conditions:
  - {id: a40_v13, terrain: tabletop_40, entry_speed_mps: 13.0}
  - {id: a40_v6, terrain: tabletop_40, entry_speed_mps: 6.0}
arms:
  - {id: dart_gated, controller: dart_gated}
  - {id: dart_s_gated, controller: dart_s_gated}
