# What `make run` executes: a small but real preregistered subset covering every stage.
profile: default
description: >
  Static authority on flat ground; natural vs static preset at 35 deg / 13 m/s
  (first contact); DART vs static preset + DART at 35 deg / 13 m/s (post touchdown); the
  tabletop calibration and DART vs DART-S at 35 deg / 13 m/s (post touchdown); the
  physics-option ablation (all on; aero, wheel drag, motor, tyre each off) at 35 and 40
  deg / 13 m/s.
studies: [static_authority, first_contact_35_13, post_touchdown_35_13, calibration_tabletop,
          dart_s_35_13, ablation_all_on, ablation_no_aero, ablation_no_wheel_drag,
          ablation_no_motor, ablation_no_tyre]
claims: [first_contact, post_touchdown, dart_s]
