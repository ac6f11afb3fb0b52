# The mirror lowers takeoff and first-contact pitch (one-sided, confirmatory); its first-contact
# success, descriptive.
family: nose_down
description: >
  the nose-down mirror reverses the preset's pitch shifts
study: nose_down_20_13
contrasts:
  - {id: nd_takeoff_pitch_nose_down_vs_natural, status: confirmatory, condition: a20_v13, arm_a: nose_down, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: less, gates: confirmatory}
  - {id: nd_contact_pitch_nose_down_vs_natural, status: confirmatory, condition: a20_v13, arm_a: nose_down, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: less, gates: confirmatory}
  - {id: nd_ok_nose_down_vs_natural, status: descriptive, condition: a20_v13, arm_a: nose_down, arm_b: natural,
     endpoint: first_contact_ok, alternative: two-sided, gates: descriptive}
