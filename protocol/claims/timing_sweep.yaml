# Screening rows: each lead time against the static preset, first-contact pitch and success.
family: timing_sweep
description: >
  timed preset lead-time screening at 35 deg / 11.5 m/s
study: timing_sweep_11_5
contrasts:
  - {id: ts_contact_pitch_t005_vs_static, status: descriptive, condition: a35_v11_5, arm_a: timed_t005, arm_b: static,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: ts_contact_pitch_t015_vs_static, status: descriptive, condition: a35_v11_5, arm_a: timed_t015, arm_b: static,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: ts_contact_pitch_t025_vs_static, status: descriptive, condition: a35_v11_5, arm_a: timed_t025, arm_b: static,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: ts_contact_pitch_t035_vs_static, status: descriptive, condition: a35_v11_5, arm_a: timed_t035, arm_b: static,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: ts_contact_pitch_t045_vs_static, status: descriptive, condition: a35_v11_5, arm_a: timed_t045, arm_b: static,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: ts_contact_pitch_t055_vs_static, status: descriptive, condition: a35_v11_5, arm_a: timed_t055, arm_b: static,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: ts_ok_t005_vs_static, status: descriptive, condition: a35_v11_5, arm_a: timed_t005, arm_b: static,
     endpoint: first_contact_ok, alternative: two-sided, gates: descriptive}
  - {id: ts_ok_t015_vs_static, status: descriptive, condition: a35_v11_5, arm_a: timed_t015, arm_b: static,
     endpoint: first_contact_ok, alternative: two-sided, gates: descriptive}
  - {id: ts_ok_t025_vs_static, status: descriptive, condition: a35_v11_5, arm_a: timed_t025, arm_b: static,
     endpoint: first_contact_ok, alternative: two-sided, gates: descriptive}
  - {id: ts_ok_t035_vs_static, status: descriptive, condition: a35_v11_5, arm_a: timed_t035, arm_b: static,
     endpoint: first_contact_ok, alternative: two-sided, gates: descriptive}
  - {id: ts_ok_t045_vs_static, status: descriptive, condition: a35_v11_5, arm_a: timed_t045, arm_b: static,
     endpoint: first_contact_ok, alternative: two-sided, gates: descriptive}
  - {id: ts_ok_t055_vs_static, status: descriptive, condition: a35_v11_5, arm_a: timed_t055, arm_b: static,
     endpoint: first_contact_ok, alternative: two-sided, gates: descriptive}
