# Robustness variant mass_hi: the preset's takeoff and landing gains persist (one-sided).
family: robust_mass_hi
description: >
  preset takeoff and landing gains under mass +20 % (mass.scale 1.2)
study: robust_mass_hi_20_13
contrasts:
  - {id: rb_mass_hi_takeoff_pitch_preset_vs_natural, status: confirmatory, condition: a20_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: confirmatory}
  - {id: rb_mass_hi_contact_pitch_preset_vs_natural, status: confirmatory, condition: a20_v13, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: greater, gates: confirmatory}
