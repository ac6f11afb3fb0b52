# Held-out interpolation (paper Sec. V-C: two held-out conditions, 24/24 vs 0/24 and 24/24 vs
# 2/24, descriptive because of speed dispersion): DART-S versus DART at 35 deg / 10.5 and
# 35 deg / 14 m/s, between the calibration speeds 10 / 11 and 13.5 / 14.5 of calibration_full
# (not calibration points themselves). Held out in speed only: the baseline table does not
# interpolate across angles (docs/selector.md, baseline prediction table: angle within angle_tol_deg = 2.5 deg
# of a calibrated angle), and a sample session at 37.5 deg / 13 m/s abstained with
# baseline_unsupported on every request. 8 x 3.
study: held_out_interpolation
description: >
  DART versus DART-S at two held-out tabletop speeds (35 deg / 10.5 and 14 m/s); 8 sessions x 3 pairs.
seed: 2019
noise: standard
sessions: 8
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
calibrated_by: calibration_full
conditions:
  - {id: a35_v10_5, terrain: tabletop_35, entry_speed_mps: 10.5}
  - {id: a35_v14, terrain: tabletop_35, entry_speed_mps: 14.0}
arms:
  - {id: dart, controller: dart}
  - {id: dart_s, controller: dart_s}
