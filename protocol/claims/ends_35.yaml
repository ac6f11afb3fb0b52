# Takeoff-only and both-ends presets versus the natural jump at 35 deg / 13 m/s (one-sided
# landing gains, confirmatory); both ends minus takeoff only, two-sided, descriptive.
family: ends_35
description: >
  landing gain of the preset with the command held to landing or released at liftoff (35 deg)
study: ends_35_13
contrasts:
  - {id: en35_takeoff_pitch_both_vs_natural, status: confirmatory, condition: a35_v13, arm_a: preset_both, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: confirmatory}
  - {id: en35_contact_pitch_both_vs_natural, status: confirmatory, condition: a35_v13, arm_a: preset_both, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: greater, gates: confirmatory}
  - {id: en35_contact_pitch_takeoff_vs_natural, status: confirmatory, condition: a35_v13, arm_a: preset_takeoff, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: greater, gates: confirmatory}
  - {id: en35_contact_pitch_both_vs_takeoff, status: descriptive, condition: a35_v13, arm_a: preset_both, arm_b: preset_takeoff,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: descriptive}
