# DART-S versus DART at the 35° tabletop, 13 m/s, post-touchdown criterion (as in the
# paper's boundary studies, Sec. V-A; here at the default profile's 35°/13 point). The
# selector arm embeds the tables of calibration_tabletop, whose sessions are disjoint from
# these.
study: dart_s_35_13
description: >
  35 deg tabletop fillet ramp, 3 m rise, 13 m/s: DART (neutral ground action) versus DART-S
  (joint selector on calibration_tabletop, then DART), post-touchdown criterion; 8 sessions
  x 3 pairs.
seed: 1005
noise: standard
sessions: 8
pairs_per_session: 3
timeout_s: 30.0
physics_dt_s: 0.001
calibrated_by: calibration_tabletop
conditions:
  - {id: a35_v13, terrain: tabletop_35, entry_speed_mps: 13.0}
arms:
  - {id: dart, controller: dart}
  - {id: dart_s, controller: dart_s}
