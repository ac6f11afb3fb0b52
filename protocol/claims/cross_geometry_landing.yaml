# Preset-minus-natural first-contact pitch per angle (Fig. 3; the paper's open markers are
# non-significant angles, e.g. 30 deg), two-sided; Holm over the five angles.
family: cross_geometry_landing
description: >
  preset landing-pitch difference at 13 m/s across five ramp angles
study: cross_geometry_13
contrasts:
  - {id: cg_contact_pitch_preset_vs_natural_a20, status: confirmatory, condition: a20_v13, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: confirmatory}
  - {id: cg_contact_pitch_preset_vs_natural_a25, status: confirmatory, condition: a25_v13, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: confirmatory}
  - {id: cg_contact_pitch_preset_vs_natural_a30, status: confirmatory, condition: a30_v13, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: confirmatory}
  - {id: cg_contact_pitch_preset_vs_natural_a35, status: confirmatory, condition: a35_v13, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: confirmatory}
  - {id: cg_contact_pitch_preset_vs_natural_a40, status: confirmatory, condition: a40_v13, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: two-sided, gates: confirmatory}
