# The confirmed 0.35 s schedule against static and natural (first-contact pitch, two-sided,
# confirmatory); the worst 0.15 s schedule, descriptive.
family: timing_confirm
description: >
  best and worst timed schedules against static and natural at 11.5 m/s
study: timing_confirm_11_5
contrasts:
  - {id: tc_contact_pitch_t035_vs_static, status: confirmatory, condition: a35_v11_5, arm_a: timed_t035, arm_b: static,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: confirmatory}
  - {id: tc_contact_pitch_t035_vs_natural, status: confirmatory, condition: a35_v11_5, arm_a: timed_t035, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: confirmatory}
  - {id: tc_contact_pitch_t015_vs_static, status: descriptive, condition: a35_v11_5, arm_a: timed_t015, arm_b: static,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
  - {id: tc_contact_pitch_t015_vs_natural, status: descriptive, condition: a35_v11_5, arm_a: timed_t015, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
