# CI: descriptive contrasts on jump endpoints (S = 2 cannot reach alpha).
family: ci_jump
description: descriptive only; exercises binary and continuous endpoints
study: ci_jump
contrasts:
  - id: ci_takeoff_pitch_preset_vs_natural
    status: descriptive
    condition: a20_r1_v8
    arm_a: preset
    arm_b: natural
    endpoint: takeoff_pitch_rad
    alternative: greater
    gates: descriptive
  - id: ci_first_contact_ok_preset_vs_natural
    status: descriptive
    condition: a20_r1_v8
    arm_a: preset
    arm_b: natural
    endpoint: first_contact_ok
    alternative: two-sided
    gates: descriptive
  - id: ci_peak_decel_land_vs_preset
    status: descriptive
    condition: a20_r1_v8
    arm_a: preset_land
    arm_b: preset
    endpoint: peak_decel_cfc10_g
    alternative: two-sided
    gates: descriptive
