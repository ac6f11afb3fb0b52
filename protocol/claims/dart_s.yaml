# DART-S versus DART at 35°/13 m/s. Where the calibration shows no preset evidence the
# selector abstains to DART and the effect is zero by construction: two-sided.
family: dart_s
description: DART-S changes post-touchdown success relative to DART
study: dart_s_35_13
contrasts:
  - id: ds_ok_dart_s_vs_dart
    status: confirmatory
    condition: a35_v13
    arm_a: dart_s
    arm_b: dart
    endpoint: post_touchdown_ok
    alternative: two-sided
    gates: confirmatory
  - id: ds_contact_pitch_dart_s_vs_dart
    status: descriptive
    condition: a35_v13
    arm_a: dart_s
    arm_b: dart
    endpoint: first_contact_pitch_rad
    alternative: two-sided
    gates: descriptive
  - id: ds_peak_decel_dart_s_vs_dart
    status: descriptive
    condition: a35_v13
    arm_a: dart_s
    arm_b: dart
    endpoint: peak_decel_cfc10_g
    alternative: two-sided
    gates: descriptive
