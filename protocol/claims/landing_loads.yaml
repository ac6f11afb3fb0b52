# CFC 10 landing loads and first-contact pitch at the boundary conditions (paper Sec. V-D:
# historical guarded medians about 33 g DART and 43 g DART-S), descriptive.
family: landing_loads
description: >
  CFC 10 peak deceleration and first-contact pitch of DART-S versus DART
study: boundary
contrasts:
  - {id: ll_peak_decel_dart_s_vs_dart_a40_v13, status: descriptive, condition: a40_v13, arm_a: dart_s, arm_b: dart,
     endpoint: peak_decel_cfc10_g, alternative: two-sided, gates: descriptive}
  - {id: ll_peak_decel_dart_s_vs_dart_a35_v15, status: descriptive, condition: a35_v15, arm_a: dart_s, arm_b: dart,
     endpoint: peak_decel_cfc10_g, alternative: two-sided, gates: descriptive}
  - {id: ll_peak_decel_dart_s_vs_dart_a35_v16, status: descriptive, condition: a35_v16, arm_a: dart_s, arm_b: dart,
     endpoint: peak_decel_cfc10_g, alternative: two-sided, gates: descriptive}
  - {id: ll_contact_pitch_dart_s_vs_dart_a40_v13, status: descriptive, condition: a40_v13, arm_a: dart_s, arm_b: dart,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: ll_contact_pitch_dart_s_vs_dart_a35_v15, status: descriptive, condition: a35_v15, arm_a: dart_s, arm_b: dart,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: ll_contact_pitch_dart_s_vs_dart_a35_v16, status: descriptive, condition: a35_v16, arm_a: dart_s, arm_b: dart,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
