# Robustness variant mass_lo: the preset's takeoff and landing gains persist (one-sided).
family: robust_mass_lo
description: >
  preset takeoff and landing gains under mass -20 % (mass.scale 0.8)
study: robust_mass_lo_20_13
contrasts:
  - {id: rb_mass_lo_takeoff_pitch_preset_vs_natural, status: confirmatory, condition: a20_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: confirmatory}
  - {id: rb_mass_lo_contact_pitch_preset_vs_natural, status: confirmatory, condition: a20_v13, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: greater, gates: confirmatory}
