# Preset versus natural jump at 35°/13 m/s. Holm is applied over all four contrasts of
# the family (descriptive rows included, which only makes the bound more conservative).
family: first_contact
description: the static nose-up preset shifts the takeoff state and first-contact pitch
study: first_contact_35_13
contrasts:
  - id: fc_takeoff_pitch_preset_vs_natural
    status: confirmatory
    condition: a35_v13
    arm_a: preset
    arm_b: natural
    endpoint: takeoff_pitch_rad
    alternative: greater
    gates: confirmatory
  - id: fc_contact_pitch_preset_vs_natural
    status: confirmatory
    condition: a35_v13
    arm_a: preset
    arm_b: natural
    endpoint: first_contact_pitch_rad
    alternative: greater
    gates: confirmatory
  - id: fc_ok_preset_vs_natural
    status: descriptive
    condition: a35_v13
    arm_a: preset
    arm_b: natural
    endpoint: first_contact_ok
    alternative: two-sided
    gates: descriptive
  - id: fc_takeoff_rate_preset_vs_natural
    status: descriptive
    condition: a35_v13
    arm_a: preset
    arm_b: natural
    endpoint: takeoff_pitch_rate_radps
    alternative: two-sided
    gates: descriptive
