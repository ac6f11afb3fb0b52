# Static preset + DART versus DART at 35°/13 m/s. A prototype of this platform saw DART
# recover every case at this condition, so the direction is not presumed: two-sided.
family: post_touchdown
description: adding the static preset to DART changes post-touchdown success
study: post_touchdown_35_13
contrasts:
  - id: ptd_ok_preset_dart_vs_dart
    status: confirmatory
    condition: a35_v13
    arm_a: preset_dart
    arm_b: dart
    endpoint: post_touchdown_ok
    alternative: two-sided
    gates: confirmatory
  - id: ptd_contact_pitch_preset_dart_vs_dart
    status: descriptive
    condition: a35_v13
    arm_a: preset_dart
    arm_b: dart
    endpoint: first_contact_pitch_rad
    alternative: two-sided
    gates: descriptive
  - id: ptd_peak_decel_preset_dart_vs_dart
    status: descriptive
    condition: a35_v13
    arm_a: preset_dart
    arm_b: dart
    endpoint: peak_decel_cfc10_g
    alternative: two-sided
    gates: descriptive
