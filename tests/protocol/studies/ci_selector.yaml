# CI: DART vs DART-S at 8 m/s, between the two ci calibration points. The class's support
# box spans 7.5-8.5 m/s at the one calibrated angle, so the arm sets δα = 0 and δv = 0.1
# m/s, and radii of 0.75 (normalised) reach the points 0.5 m/s away.
study: ci_selector
description: DART versus DART-S (joint) at the ci jump, on ci_calibration, 2 x 1 pair
seed: 9012
noise: standard
sessions: 2
pairs_per_session: 1
timeout_s: 10.0
physics_dt_s: 0.001
calibrated_by: ci_calibration
conditions:
  - id: a20_r1_v8
    terrain: tabletop_20
    terrain_overrides: {rise_m: 1.0, fillet_radius_m: 5.0, gap_m: 5.0}
    entry_speed_mps: 8.0
arms:
  - {id: dart, controller: dart}
  - id: dart_s
    controller: dart_s
    params:
      selector:
        delta_angle_deg: 0.0
        delta_speed_mps: 0.1
        support:
          calmap_radius: {static: 0.75, timed: 0.75}
          outcome_radius: {static: 0.75, timed: 0.75}
