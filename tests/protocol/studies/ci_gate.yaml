# CI: the DART speed gate once, cheaply, on ci_calibration's gate table. The ci jump is
# too small for DART to fail the post-touchdown criterion, so ci_calibration's gate rule
# adds a landing-pitch bound (10 deg): by ci_calibration's own DART runs the 7.5 m/s row
# is infeasible (first-contact pitch about -12 deg) and the 8.5 m/s row feasible (about
# -5 deg). At 7.5 m/s the gate refuses (no feasible row below), at 8.5 m/s it passes.
# Arms: gated DART and gated DART-S with ci_selector's selector params.
study: ci_gate
description: gated DART and gated DART-S at the ci jump, 7.5 (refuse) and 8.5 m/s (pass), 2 x 1 pair
seed: 9051
noise: standard
sessions: 2
pairs_per_session: 1
timeout_s: 10.0
physics_dt_s: 0.001
calibrated_by: ci_calibration
conditions:
  - id: a20_r1_v7_5
    terrain: tabletop_20
    terrain_overrides: {rise_m: 1.0, fillet_radius_m: 5.0, gap_m: 5.0}
    entry_speed_mps: 7.5
  - id: a20_r1_v8_5
    terrain: tabletop_20
    terrain_overrides: {rise_m: 1.0, fillet_radius_m: 5.0, gap_m: 5.0}
    entry_speed_mps: 8.5
arms:
  - {id: dart_gated, controller: dart_gated}
  - id: dart_s_gated
    controller: dart_s_gated
    params:
      selector:
        delta_angle_deg: 0.0
        delta_speed_mps: 0.1
        support:
          calmap_radius: {static: 0.75, timed: 0.75}
          outcome_radius: {static: 0.75, timed: 0.75}
