# What `make run` executes: a small but real preregistered subset covering every stage.
profile: default
description: >
  Static authority on flat ground; natural vs static preset at 35 deg / 13 m/s
  (first contact); DART vs static preset + DART at 35 deg / 13 m/s (post touchdown); the
  tabletop calibration and DART vs DART-S at 35 deg / 13 m/s (post touchdown); the
  physics-option ablation (all on; aero, wheel drag, motor, tyre each off) at 35 and 40
  deg / 13 m/s; the stage-1 boundary scan over 4 ramp angles x 5 entry speeds (DART vs
  preset + DART) and its stage 2: DART vs DART-S at 40 deg / 13 m/s and at the located
  condition.
studies: [static_authority, first_contact_35_13, post_touchdown_35_13, calibration_tabletop,
          dart_s_35_13, ablation_all_on, ablation_no_aero, ablation_no_wheel_drag,
          ablation_no_motor, ablation_no_tyre, boundary_scan_stage1, boundary_40_13]
claims: [first_contact, post_touchdown, dart_s, boundary_40_13]
# Side-view replays (results/replays/, report section "Replays"): re-simulated from the
# session spec and verified against the recorded events.
replays:
  - {study: dart_s_35_13, condition: a35_v13, arms: [dart, dart_s], session: 1, pair: 1}
  - {study: boundary_40_13, condition: a40_v13, arms: [dart, dart_s], session: 1, pair: 1}
