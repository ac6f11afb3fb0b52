# Robustness variant cog_fwd: the preset's takeoff and landing gains persist (one-sided).
family: robust_cog_fwd
description: >
  preset takeoff and landing gains under chassis COM 0.10 m forward (the paper gives no magnitude; our choice)
study: robust_cog_fwd_20_13
contrasts:
  - {id: rb_cog_fwd_takeoff_pitch_preset_vs_natural, status: confirmatory, condition: a20_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rad, alternative: greater, gates: confirmatory}
  - {id: rb_cog_fwd_contact_pitch_preset_vs_natural, status: confirmatory, condition: a20_v13, arm_a: preset, arm_b: natural,
     endpoint: first_contact_pitch_rad, alternative: greater, gates: confirmatory}
