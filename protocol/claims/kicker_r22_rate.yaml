# Preset-minus-natural takeoff pitch rate per speed, two-sided (the paper's sign tests), Holm
# over the ladder.
family: kicker_r22_rate
description: >
  held-out R = 22 m kicker ladder: takeoff pitch-rate shift
study: kicker_r22_ladder
contrasts:
  - {id: kr22_takeoff_rate_preset_vs_natural_v11, status: confirmatory, condition: k_v11, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: confirmatory}
  - {id: kr22_takeoff_rate_preset_vs_natural_v12, status: confirmatory, condition: k_v12, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: confirmatory}
  - {id: kr22_takeoff_rate_preset_vs_natural_v13, status: confirmatory, condition: k_v13, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: confirmatory}
  - {id: kr22_takeoff_rate_preset_vs_natural_v14_2, status: confirmatory, condition: k_v14_2, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: confirmatory}
  - {id: kr22_takeoff_rate_preset_vs_natural_v15_5, status: confirmatory, condition: k_v15_5, arm_a: preset, arm_b: natural,
     endpoint: takeoff_pitch_rate_radps, alternative: two-sided, gates: confirmatory}
