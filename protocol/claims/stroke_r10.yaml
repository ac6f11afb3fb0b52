# Stroke ratio 10 %: the preset raises takeoff pitch and first-contact pitch (one-sided,
# Holm over the family's two contrasts).
family: stroke_r10
description: >
  preset takeoff and landing authority at stroke ratio 10 %
study: stroke_r10_20_13
contrasts:
  - {id: st10_takeoff_pitch_preset_vs_natural, status: confirmatory, condition: a20_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: confirmatory}
  - {id: st10_contact_pitch_preset_vs_natural, status: confirmatory, condition: a20_v13, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: greater, gates: confirmatory}
